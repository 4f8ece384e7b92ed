"""Configurations: the TOML file's keys (docs/usage.md, ``dipte config``), read, checked and
turned into a model.

``load_config(path)`` reads a file, ``parse_config(text)`` a string, ``Config()`` is the
embedded default; ``check_config`` runs the checks that span keys, ``config_keys`` lists
every key with its description, ``default_config_toml`` gives the embedded default's text and
``model_from_config`` the ModelSpec a configuration describes.
"""
from ._core import Config, check_config, config_keys, default_config_toml, load_config, model_from_config, parse_config

__all__ = ["Config", "load_config", "parse_config", "check_config", "config_keys", "default_config_toml",
           "model_from_config"]
