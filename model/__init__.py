"""The EgoEV-HandPose reference model in PyTorch: configs, modules, geometry, complexity."""
from .config import ConfigError, ModelConfig, available_configs, config_from_dict, load_config
from .egoev import EgoEVHandPose, create_model

__all__ = ["ConfigError", "EgoEVHandPose", "ModelConfig", "available_configs", "config_from_dict",
           "create_model", "load_config"]
