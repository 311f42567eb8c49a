# The browser viewer (web/) in headless Chromium (Debian's /usr/bin/chromium, driven by
# playwright-core from web/node_modules) against the real `graspsim serve` on a real trial.
# Missing node, node_modules or chromium make the test FAIL with what to install, never skip:
# CI installs them through scripts/setup.sh, so a skip would hide a broken setup.
find_program(GRASPSIM_NODE node)
if(GRASPSIM_NODE)
  add_test(NAME web.viewer
           COMMAND ${GRASPSIM_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/viewer.test.mjs)
else()
  add_test(NAME web.viewer
           COMMAND sh -c "echo 'web.viewer: node is not installed: apt-get install nodejs npm (scripts/setup.sh does)' >&2; exit 1")
endif()
# About 60-100 s alone (a trial, a 4-trial live campaign, then that campaign served for 50 trial
# switches and the URL/keys pages); the limit leaves room for a parallel ctest on two cores.
set_tests_properties(web.viewer PROPERTIES
  ENVIRONMENT "GRASPSIM_BIN=$<TARGET_FILE:graspsim>;GRASPSIM_ARTIFACTS=${CMAKE_BINARY_DIR}/artifacts"
  TIMEOUT 300
  LABELS web)
