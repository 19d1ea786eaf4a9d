# The study report page's assets (apps/lumis/report_assets.h): Vega and Vega-Lite from npm, at
# the versions report/package-lock.json pins, installed by `npm ci` into the build directory
# (report/node_modules there, never in the source tree), then compiled into lumis with the page's
# own script and style. playwright-core, the browser driver of the page's test, comes with them.
# node and npm must be on PATH (scripts/install-deps installs Debian's nodejs where node is
# missing; Node.js carries its own npm, and Debian's npm package conflicts with it).
find_program(LUMIS_NODE node)
find_program(LUMIS_NPM npm)
if(NOT LUMIS_NODE OR NOT LUMIS_NPM)
  message(FATAL_ERROR "lumis needs node and npm on PATH to build the study report page "
                      "(its charting library comes from npm): run scripts/install-deps")
endif()

set(LUMIS_REPORT_DIR ${PROJECT_BINARY_DIR}/report)
set(LUMIS_REPORT_NODE_MODULES ${LUMIS_REPORT_DIR}/node_modules)
file(MAKE_DIRECTORY ${LUMIS_REPORT_DIR})
set(report_src ${PROJECT_SOURCE_DIR}/report)

# The lockfile is the dependency: a new one reinstalls, an unchanged one never reaches the
# registry again. --ignore-scripts: no package's install script runs during the build.
add_custom_command(
  OUTPUT ${LUMIS_REPORT_DIR}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy ${report_src}/package.json ${report_src}/package-lock.json
          ${LUMIS_REPORT_DIR}
  COMMAND ${LUMIS_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${LUMIS_REPORT_DIR}/npm-ci.stamp
  WORKING_DIRECTORY ${LUMIS_REPORT_DIR}
  DEPENDS ${report_src}/package.json ${report_src}/package-lock.json
  COMMENT "npm ci: the report page's charting library and its test's browser driver"
  VERBATIM)

set(vega_js ${LUMIS_REPORT_NODE_MODULES}/vega/build/vega.min.js)
set(vega_lite_js ${LUMIS_REPORT_NODE_MODULES}/vega-lite/build/vega-lite.min.js)
add_custom_command(
  OUTPUT ${LUMIS_REPORT_DIR}/report_assets.cpp
  COMMAND ${LUMIS_NODE} ${report_src}/embed.js ${LUMIS_REPORT_DIR}/report_assets.cpp
          vega_js=${vega_js} vega_lite_js=${vega_lite_js}
          page_js=${report_src}/page.js page_css=${report_src}/page.css
  DEPENDS ${LUMIS_REPORT_DIR}/npm-ci.stamp ${report_src}/embed.js ${report_src}/page.js
          ${report_src}/page.css
  COMMENT "Embedding the report page's scripts and style"
  VERBATIM)
