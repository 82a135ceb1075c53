"""Stereo data: the sample schema, readers for public datasets, procedural scenes, the Parquet store."""
