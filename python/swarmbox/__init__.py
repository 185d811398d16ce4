"""swarmbox: simulate teams of differential-drive robots (docs/python.md).

    import swarmbox
    result = swarmbox.run("paper/fig3", set={"controller.c": 4})
    result.metrics["formation_error"], result.trajectory["x"]

    sim = swarmbox.Simulation("paper/fig2")
    while not sim.done:
        obs = sim.observe()          # neighbours and ray scan, as the built-in law sees them
        sim.step(my_law(obs))        # (n, 2) array of (u, omega); step() runs the scenario's law
"""
import os as _os

from ._swarmbox import (InputError, RunResult, RuntimeFailure, Simulation, run,  # noqa: F401
                        scenario_dir)
from . import _swarmbox

# Installed as PREFIX/lib/python3.X/dist-packages/swarmbox/: the shipped scenarios are in
# PREFIX/share/swarmbox/scenarios (used unless SWARMBOX_SCENARIOS is set; skipped if absent).
_prefix = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), *[_os.pardir] * 4))
_swarmbox._set_installed_scenario_dir(_os.path.join(_prefix, "share", "swarmbox", "scenarios"))

__all__ = ["run", "Simulation", "RunResult", "InputError", "RuntimeFailure", "scenario_dir"]
