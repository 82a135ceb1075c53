"""Exceptions that mean "the user gave bad input"; the CLI prints them as one line, no traceback."""


class UserError(Exception):
    """Bad input from the user (a path, a config, a flag). The message says what is wrong and what to do."""


class ConfigError(UserError):
    """A configuration file or value failed validation."""


class DataError(UserError):
    """A data file or dataset root is missing, unreadable or laid out wrongly."""
