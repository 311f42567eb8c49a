# graspsim_engine_ode: the ODE backend (README.md here). Debian's ODE is double precision (dDOUBLE,
# set by its installed ode/precision.h).
graspsim_add_engine(ode ode libode-dev)
