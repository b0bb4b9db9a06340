"""wxavoid executable specification: sizes, parameters, requirements and the
Python reference planner that the generated C core must reproduce exactly."""

from wxavoid.spec.core.errors import WxaError
from wxavoid.spec.core.params import Params, PlannerSpec, DEFAULT_SPEC, SMALL_SPEC, SPECS

__all__ = ["WxaError", "Params", "PlannerSpec", "DEFAULT_SPEC", "SMALL_SPEC", "SPECS"]
