"""Built-in stage kinds: thin adapters over the public APIs of booster.data / generate / train / evaluate,
plus dependency-free toy stages (``toy_*``) used to smoke-test the DAG layer and a cluster set-up."""
