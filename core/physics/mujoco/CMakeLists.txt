# graspsim_engine_mujoco: the MuJoCo backend (README.md here). Debian's MuJoCo 2.2.2 ships no
# pkg-config module, so its header and library are found directly.
graspsim_add_engine_by_files(mujoco mujoco/mujoco.h mujoco libmujoco-dev)
