# graspsim_engine_bullet: the Bullet backend (README.md here). Debian's double-precision build.
graspsim_add_engine(bullet bullet-float64 libbullet-dev BT_USE_DOUBLE_PRECISION)
