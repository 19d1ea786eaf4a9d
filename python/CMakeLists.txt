# The Python module `lumis`, built into build/python/ for Debian's /usr/bin/python3 (the python3
# first on PATH may be another interpreter, without numpy, pytest and nbclient):
#   PYTHONPATH=build/python /usr/bin/python3 -c "import lumis"
# It sits above every layer, like the CLI, and shares the CLI's render set-up
# (lumis_render_setup) and study runner (lumis_study), so that a render from Python equals
# `lumis render` bit for bit and a study `lumis study`.
set(LUMIS_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the Python the module is built for and its tests run with")
set(Python3_EXECUTABLE ${LUMIS_PYTHON_EXECUTABLE} CACHE FILEPATH "" FORCE)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# Python3 found first: Debian's pybind11 config then uses CMake's FindPython.
find_package(pybind11 CONFIG REQUIRED)

file(GLOB LUMIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(lumis_python MODULE ${LUMIS_PYTHON_SOURCES})
set_target_properties(lumis_python PROPERTIES OUTPUT_NAME lumis
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(lumis_python PRIVATE lumis_study lumis_render_setup lumis fmt::fmt Threads::Threads)
# The static libraries' symbols stay inside the module: not exported, so bound and called
# directly, as in the CLI, rather than through the PLT (0.6 % of a render's instructions).
target_link_options(lumis_python PRIVATE -Wl,--exclude-libs,ALL)

# The tests: pytest on python/tests/ (every binding against the C++ it calls, bad input, the
# render against the CLI's), and the lecture notebook executed through nbclient.
add_test(NAME python
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(python PROPERTIES LABELS unit TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LUMIS_CLI=$<TARGET_FILE:lumis_cli>")
add_test(NAME notebook
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                 ${PROJECT_SOURCE_DIR}/notebooks/monte-carlo-illumination.ipynb
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(notebook PROPERTIES LABELS unit TIMEOUT 180
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPLBACKEND=Agg;PYDEVD_DISABLE_FILE_VALIDATION=1")
