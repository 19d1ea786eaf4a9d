cmake_minimum_required(VERSION 3.25)
project(lumis LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# We never read errno after a math call; without this, every sqrt and pow keeps a slow path
# that sets it, and sqrt cannot become one instruction.
add_compile_options(-fno-math-errno)

# The sanitizer build (`make sanitize`, in a build directory of its own): every library and test
# with AddressSanitizer (and LeakSanitizer) and UndefinedBehaviorSanitizer; undefined behaviour
# aborts the test instead of printing and going on, so a report cannot pass unseen.
option(LUMIS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(LUMIS_SANITIZE)
  set(LUMIS_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
  # -O1 after the build type's -O3: instrumented code at -O3 takes three times as long to
  # compile as plain -O3, at -O1 half as long again (measured on tests/render/); the whole
  # CI run must fit its 30 minutes. Reports still name each function of the stack.
  add_compile_options(${LUMIS_SANITIZE_FLAGS} -O1)
  add_link_options(${LUMIS_SANITIZE_FLAGS})
endif()
# The libFuzzer targets of fuzz/ (`make fuzz`; clang only).
option(LUMIS_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(Imath REQUIRED)
find_package(PNG REQUIRED)
# OpenImageIO, found by hand: Debian's CMake package config of it refers to the command-line tools
# of openimageio-tools (/usr/bin/iconvert, …), which pull in Qt; the library alone is enough.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(OpenImageIO::OpenImageIO UNKNOWN IMPORTED)
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
  IMPORTED_LOCATION ${OIIO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${OIIO_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES ${OIIO_UTIL_LIBRARY})
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED) # study files (apps/lumis/study_file.cpp)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The library: one target per layer, i.e. per folder of src/lumis/ (DESIGN.md, "The data path").
# cmake/lumis_layers.cmake holds the table of which layer may use which; lumis_add_layer refuses a
# link the table does not allow, so the link graph cannot drift from the rule. Each layer links
# PUBLIC only the layers below it that it uses (their headers are in its headers), and PRIVATE the
# packages only its .cpp files include: a static library still passes those on to the final link,
# but their include directories stay out of the layers above (Embree stays inside geometry).
include(cmake/lumis_layers.cmake)

# Position-independent code, so that the Python module (a shared object) links the same
# libraries as the CLI. Without semantic interposition: -fPIC alone lets any exported function
# be replaced at load time, so g++ stops inlining and calling directly within a file, which cost
# the CLI 4.4 % more instructions per render (callgrind, builtin:cornell-box 64x64, 4 spp);
# lumis never interposes its own functions.
function(lumis_position_independent target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

# lumis_add_layer(<layer> [LAYERS <layer>...] [PUBLIC <lib>...] [PRIVATE <lib>...])
# Builds lumis_<layer> from src/lumis/<layer>/**/*.cpp: a static library, or an INTERFACE library
# if the folder holds headers only.
function(lumis_add_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LAYERS;PUBLIC;PRIVATE")
  if(NOT layer IN_LIST LUMIS_LAYERS)
    message(FATAL_ERROR "lumis_add_layer(${layer}): not a layer of cmake/lumis_layers.cmake")
  endif()
  foreach(below IN LISTS arg_LAYERS)
    if(NOT below IN_LIST LUMIS_LAYER_ALLOWS_${layer})
      string(REPLACE ";" " " allowed "${LUMIS_LAYER_ALLOWS_${layer}}")
      message(FATAL_ERROR "lumis_add_layer(${layer}): may not use layer '${below}' "
                          "(allowed: ${allowed}); see cmake/lumis_layers.cmake")
    endif()
    if(NOT TARGET lumis_${below})
      message(FATAL_ERROR "lumis_add_layer(${layer}): declare layer '${below}' before it")
    endif()
  endforeach()
  list(TRANSFORM arg_LAYERS PREPEND lumis_)

  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/lumis/${layer}/*.cpp)
  if(sources)
    add_library(lumis_${layer} STATIC ${sources})
    set(scope PUBLIC)
    target_link_libraries(lumis_${layer} PRIVATE ${arg_PRIVATE})
  else()
    add_library(lumis_${layer} INTERFACE)
    set(scope INTERFACE)
    if(arg_PRIVATE)
      message(FATAL_ERROR "lumis_add_layer(${layer}): a header-only layer has no PRIVATE links")
    endif()
  endif()
  # All layers share the include root src/ ("lumis/<layer>/x.h"), so the include directory alone
  # does not keep a layer from seeing the headers above it: the CTest test `layering` does that.
  target_include_directories(lumis_${layer} ${scope} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(lumis_${layer} ${scope} ${arg_LAYERS} ${arg_PUBLIC})
  lumis_position_independent(lumis_${layer})
endfunction()

lumis_add_layer(math)
# The measured spectra pbrt-v4 scene files name (math/named_spectra.h); env LUMIS_SPECTRA_DIR
# overrides it at run time.
target_compile_definitions(lumis_math PRIVATE
  LUMIS_DEFAULT_SPECTRA_DIR="${CMAKE_SOURCE_DIR}/../shared/spectra")
# The RGB → spectrum coefficient table of sRGB (math/rgb_to_spectrum_table.h), fitted by lumis'
# own Gauss–Newton fit when the build starts and read at run time (env LUMIS_RGB_TABLE
# overrides the path). The generator compiles the fit's few sources itself rather than linking
# lumis_math, so the table is refitted only when those change. docs/design.md gives the timings.
set(LUMIS_RGB_TABLE_SOURCES rgb_to_spectrum_table spectrum_to_rgb cie cgats piecewise_linear_spectrum)
list(TRANSFORM LUMIS_RGB_TABLE_SOURCES REPLACE "(.+)" "${PROJECT_SOURCE_DIR}/src/lumis/math/\\1.cpp")
set(LUMIS_RGB_TABLE ${PROJECT_BINARY_DIR}/srgb_to_spectrum_table.bin)
add_executable(fit_rgb_table tools/fit_rgb_table.cpp ${LUMIS_RGB_TABLE_SOURCES})
target_include_directories(fit_rgb_table PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(fit_rgb_table PRIVATE LUMIS_DEFAULT_RGB_TABLE="${LUMIS_RGB_TABLE}")
target_link_libraries(fit_rgb_table PRIVATE Threads::Threads)
add_custom_command(OUTPUT ${LUMIS_RGB_TABLE}
                   COMMAND fit_rgb_table 32 ${LUMIS_RGB_TABLE}
                   DEPENDS fit_rgb_table
                   COMMENT "Fitting the sRGB → spectrum table (32³ × 3)")
add_custom_target(lumis_rgb_table DEPENDS ${LUMIS_RGB_TABLE})
target_compile_definitions(lumis_math PRIVATE LUMIS_DEFAULT_RGB_TABLE="${LUMIS_RGB_TABLE}")
add_dependencies(lumis_math lumis_rgb_table)
# sampling/stats/ (the chi-square kit, header-only) formats its reports with fmt.
lumis_add_layer(sampling  LAYERS math PUBLIC fmt::fmt)
lumis_add_layer(samplers  LAYERS math sampling)
# metrics.h puts nlohmann::json in its interface, hence PUBLIC.
lumis_add_layer(image     LAYERS math
                          PUBLIC nlohmann_json::nlohmann_json
                          PRIVATE OpenEXR::OpenEXR Imath::Imath PNG::PNG fmt::fmt ${CMAKE_DL_LIBS})
# OpenImageIO sits in a module of its own, loaded only when an image needs it (src/plugins/
# oiio_reader.h says why).
add_library(lumis_oiio MODULE src/plugins/oiio_reader.cpp src/plugins/oiio_texture.cpp)
target_include_directories(lumis_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(lumis_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(lumis_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(lumis_image PRIVATE
  LUMIS_OIIO_PLUGIN_PATH="$<TARGET_FILE:lumis_oiio>"
  LUMIS_OIIO_PLUGIN_NAME="$<TARGET_FILE_NAME:lumis_oiio>")
add_dependencies(lumis_image lumis_oiio)
# Only geometry/*.cpp include Embree (embree_scene.h declares the handles itself); zlib reads
# gzipped PLY meshes (ply_reader.cpp).
lumis_add_layer(geometry  LAYERS math sampling PRIVATE embree fmt::fmt ZLIB::ZLIB)
lumis_add_layer(bsdfs     LAYERS math sampling PRIVATE fmt::fmt)
# Textures read images (image/texture_file.h) at surface points (geometry/interaction.h).
lumis_add_layer(textures  LAYERS math sampling image geometry PRIVATE fmt::fmt)
lumis_add_layer(materials LAYERS math bsdfs geometry textures PRIVATE fmt::fmt)
lumis_add_layer(lights    LAYERS math sampling geometry image PRIVATE fmt::fmt)
lumis_add_layer(scene     LAYERS math bsdfs geometry textures materials lights PRIVATE fmt::fmt)
lumis_add_layer(render    LAYERS math sampling samplers image scene
                          PRIVATE TBB::tbb fmt::fmt Threads::Threads)

# Convenience target: every layer, for code that sits above them all (bench/, the apps tests).
add_library(lumis INTERFACE)
list(TRANSFORM LUMIS_LAYERS PREPEND lumis_ OUTPUT_VARIABLE lumis_layer_targets)
target_link_libraries(lumis INTERFACE ${lumis_layer_targets})

# What the CLI and the Python module share (apps/lumis/render_setup.h): the render options and
# how they become a scene, an integrator, a sampler and a film; no command-line parsing.
add_library(lumis_render_setup STATIC apps/lumis/render_setup.cpp)
target_include_directories(lumis_render_setup PUBLIC ${PROJECT_SOURCE_DIR}/apps/lumis)
target_link_libraries(lumis_render_setup PUBLIC lumis_math lumis_samplers lumis_image lumis_scene
                      lumis_render PRIVATE fmt::fmt)
lumis_position_independent(lumis_render_setup)

# The study runner (apps/lumis/study_*.cpp but the subcommand's option parsing, with the files
# they call: the render options a variant is parsed with, the point plots, the report page's
# assets), shared by `lumis study` and lumis.study in Python.
file(GLOB LUMIS_STUDY_SOURCES CONFIGURE_DEPENDS apps/lumis/study_*.cpp)
list(REMOVE_ITEM LUMIS_STUDY_SOURCES ${PROJECT_SOURCE_DIR}/apps/lumis/study_command.cpp)
list(APPEND LUMIS_STUDY_SOURCES apps/lumis/render_options.cpp apps/lumis/point_plots.cpp)
include(cmake/lumis_report.cmake)
add_library(lumis_study STATIC ${LUMIS_STUDY_SOURCES} ${LUMIS_REPORT_DIR}/report_assets.cpp)
target_link_libraries(lumis_study PUBLIC lumis_render_setup lumis_math lumis_samplers lumis_image
                      lumis_scene lumis_render CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
lumis_position_independent(lumis_study)

# The CLI links the layers it includes, and the packages its own files include.
file(GLOB LUMIS_APP_SOURCES CONFIGURE_DEPENDS apps/lumis/*.cpp)
list(REMOVE_ITEM LUMIS_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/lumis/render_setup.cpp
     ${LUMIS_STUDY_SOURCES})
add_executable(lumis_cli ${LUMIS_APP_SOURCES})
target_include_directories(lumis_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/lumis)
set_target_properties(lumis_cli PROPERTIES OUTPUT_NAME lumis)
target_link_libraries(lumis_cli PRIVATE lumis_study lumis_render_setup lumis_math lumis_samplers
                      lumis_image lumis_scene lumis_render CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json TBB::tbb tomlplusplus::tomlplusplus
                      Threads::Threads)

enable_testing()
add_subdirectory(tests)

# The Python module `lumis` (python/), for Debian's /usr/bin/python3 with pybind11-dev. Not in
# the sanitizer build: an instrumented module cannot be loaded by an uninstrumented interpreter.
option(LUMIS_PYTHON "Build the Python module (python/)" ON)
if(LUMIS_PYTHON AND NOT LUMIS_SANITIZE)
  add_subdirectory(python)
endif()
if(LUMIS_FUZZ)
  add_subdirectory(fuzz)
endif()

# The sanitizer build is for the tests: timings under it mean nothing.
find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT LUMIS_SANITIZE)
  add_subdirectory(bench)
endif()
