"""One module per `booster` subcommand (see booster/cli.py for the protocol)."""
