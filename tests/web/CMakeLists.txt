# The browser viewer (web/) in headless Chromium (Debian's /usr/bin/chromium, driven by
# playwright-core from web/node_modules) against the real `graspsim serve` on a real trial.
# Missing node, node_modules or chromium make the test FAIL with what to install, never skip:
# CI installs them through scripts/setup.sh, so a skip would hide a broken setup.
find_program(GRASPSIM_NODE node)
# web.viewer: about 60-100 s alone, 190-230 s with the machine's two cores busy (a trial, a 12-trial
# live campaign, then that campaign served for 50 trial switches and the URL/keys pages). web.sidebyside: about 50-80 s alone (a 1-trial
# campaign on ode and mujoco, 12 s of it, shown side by side). The limits leave room for a
# parallel ctest on two busy cores.
function(graspsim_web_test name script timeout)
  if(GRASPSIM_NODE)
    add_test(NAME ${name} COMMAND ${GRASPSIM_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  else()
    add_test(NAME ${name}
             COMMAND sh -c "echo '${name}: node is not installed: apt-get install nodejs npm (scripts/setup.sh does)' >&2; exit 1")
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "GRASPSIM_BIN=$<TARGET_FILE:graspsim>;GRASPSIM_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts"
    TIMEOUT ${timeout}
    LABELS web)
endfunction()
graspsim_web_test(web.viewer viewer.test.mjs 420)
graspsim_web_test(web.sidebyside side-by-side.test.mjs 300)
# web.live: about 30-60 s alone (`graspsim live` driven from the page, its recording served).
graspsim_web_test(web.live live.test.mjs 300)
# web.padgeometry: under a second (the 3D viewer's tactile cell layout, plain node, no browser).
graspsim_web_test(web.padgeometry pad-geometry.test.mjs 60)
# web.sensors: about 20-40 s (a 2.5 s `graspsim sim` of the sensor bench, served and drawn).
graspsim_web_test(web.sensors sensors.test.mjs 240)
