"""check_python_package.py PREFIX: the graspsim package installed under PREFIX (on PYTHONPATH) uses
the installed assets and helpers, and simulates: a block on the table stays at rest on it."""
import os
import sys

import graspsim

prefix = os.path.realpath(sys.argv[1])
assets = graspsim.asset_dir()
assert os.path.realpath(assets) == os.path.join(prefix, "share/graspsim/assets"), assets
assert os.path.realpath(os.environ["GRASPSIM_BIN_DIR"]) == os.path.join(prefix, "bin")
assert os.path.realpath(graspsim.__file__).startswith(prefix), graspsim.__file__
sim = graspsim.Simulator(graspsim.load_scene(graspsim.asset_path("scenes/object_block.xml")), engine=graspsim.engines()[0])
start = sim.body_position("block")
sim.run(0.3)
moved = float(abs(sim.body_position("block") - start).max())
assert moved < 1e-3, f"the block at rest on the table moved {moved} m"
print(f"installed package {graspsim.__file__}: assets {assets}, block moved {moved:.2e} m in 0.3 s")
