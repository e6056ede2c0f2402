"""Design: the paper's parameter studies, matching a target, optimising over a duty cycle."""

from .matching import match
from .optimization import OBJECTIVES, OptimizationResult, optimize
from .studies import (
    TABLE_1,
    DesignChart,
    FrictionShare,
    StiffnessStudy,
    design_chart,
    friction_share,
    stiffness_study,
)

__all__ = [
    "OBJECTIVES",
    "TABLE_1",
    "DesignChart",
    "FrictionShare",
    "OptimizationResult",
    "StiffnessStudy",
    "design_chart",
    "friction_share",
    "match",
    "optimize",
    "stiffness_study",
]
