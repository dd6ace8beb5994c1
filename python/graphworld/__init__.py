"""PyTorch reference of the GraphWorld planning head (ECIG + WSCP) used by gwdebug.

The C++ implementation in core/ must agree with this module; docs/model.md lists every tensor.
"""

from .config import GraphWorldConfig
from .model import GraphWorldHead

__all__ = ["GraphWorldConfig", "GraphWorldHead"]
