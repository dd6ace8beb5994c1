"""An independent Python reference for gwdebug's NAVSIM driving score (PDMS and EPDMS).

Written from NAVSIM's code (autonomousvision/navsim) with numpy, scipy and shapely, without
looking at the C++ port; tests compare the two frame by frame. Entry point: score_scene().
"""

from .frame_score import score_scene  # noqa: F401
