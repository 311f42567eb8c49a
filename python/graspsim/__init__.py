"""graspsim: plan and test grasps of a 3-fingered Schunk SDH in simulation (docs/python.md).

    import graspsim
    scene = graspsim.load_scene(graspsim.asset_path("scenes/object_ball.xml"))
    sim = graspsim.Simulator(scene, engine="ode")
    sim.run(0.5)
    print(sim.body_position("ball"), sim.contacts)

Everything is the C++ library underneath (graspsim._graspsim): the same scene loader, stepping
loop, planner, trial and result reader as the `graspsim` command, and the same error messages.
Bad input raises graspsim.InputError (a ValueError) whose message is the CLI's "file:line: message".
"""
import os as _os

from ._graspsim import *  # noqa: F401,F403  (the bindings: Scene, Simulator, load_scene, run_trial, ...)
from ._graspsim import InputError, __version__, asset_dir, set_asset_dir  # noqa: F401


def _installed_paths():
    """(assets, bin) of an installed package (cmake --install writes _install_paths.py), else None."""
    try:
        from . import _install_paths
    except ImportError:  # a build tree: the build's own assets and helpers (the C++ defaults)
        return None
    here = _os.path.dirname(__file__)
    return tuple(_os.path.normpath(_os.path.join(here, p)) for p in (_install_paths.ASSETS, _install_paths.BIN))


def asset_path(relative):
    """A bundled asset by its path under the asset directory, e.g. 'scenes/default.xml'."""
    return _os.path.join(asset_dir(), relative)


_installed = _installed_paths()
if _installed:
    # The mesh importer (a child process of scene loads) is found through GRASPSIM_BIN_DIR.
    _os.environ.setdefault("GRASPSIM_BIN_DIR", _installed[1])
_assets = _os.environ.get("GRASPSIM_ASSETS") or (_installed and _installed[0])
if _assets:
    set_asset_dir(_assets)
