find_package(GTest REQUIRED)
include(GoogleTest)

# Test helpers, header-only. support/ (temporary directories) needs only GoogleTest; stats/ (the
# rest of the statistical kit, on top of the chi-square harness in lumis/sampling/stats/) includes
# math, sampling and fmt, so only the tests of sampling and the layers above it can use it.
add_library(lumis_test_support INTERFACE)
target_include_directories(lumis_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumis_test_support INTERFACE GTest::gtest)
add_library(lumis_test_stats INTERFACE)
target_link_libraries(lumis_test_stats INTERFACE lumis_test_support lumis_math lumis_sampling
                      fmt::fmt)

# One test executable per layer, linked to its own layer (which brings the layers below it) and
# never to `lumis`: a layer's tests then build, and link, without the layers after it. The CTest
# test `layering` checks the same for the #include lines (cmake/check_layers.cmake).
# Each entry: the folder, then what its tests link besides GoogleTest. Packages a test includes
# itself are listed too (a layer's PRIVATE packages do not hand their include directories on).
set(LUMIS_TEST_LINKS_math      lumis_math)
set(LUMIS_TEST_LINKS_sampling  lumis_sampling lumis_test_stats fmt::fmt)
set(LUMIS_TEST_LINKS_samplers  lumis_samplers lumis_test_stats)
set(LUMIS_TEST_LINKS_image     lumis_image lumis_test_support OpenEXR::OpenEXR Imath::Imath PNG::PNG
                               OpenImageIO::OpenImageIO)
set(LUMIS_TEST_LINKS_geometry  lumis_geometry)
set(LUMIS_TEST_LINKS_bsdfs     lumis_bsdfs lumis_test_stats fmt::fmt)
set(LUMIS_TEST_LINKS_textures  lumis_textures lumis_test_support)
set(LUMIS_TEST_LINKS_materials lumis_materials lumis_test_support)
set(LUMIS_TEST_LINKS_lights    lumis_lights lumis_test_stats fmt::fmt)
set(LUMIS_TEST_LINKS_scene     lumis_scene)
set(LUMIS_TEST_LINKS_render    lumis_render lumis_test_stats fmt::fmt)
# apps/ tests the CLI, above every layer; it runs it as a child process and reads its outputs.
set(LUMIS_TEST_LINKS_apps      lumis lumis_test_support nlohmann_json::nlohmann_json
                               Threads::Threads)

# Every test has one label by kind, and a time budget (TIMEOUT, seconds) by label; the sanitizer
# build (LUMIS_SANITIZE) labels its tests `sanitize` too and gives them LUMIS_SANITIZE_SLOWDOWN
# times as long. Kinds are told apart by GoogleTest name patterns (--gtest_filter syntax, matched
# against "Suite.Test", parametrized ones as "Prefix/Suite.Test/N"); a test no pattern matches
# is a `unit` test. README.md, "Tests", lists the budgets with the measured times.
#   image        renders compared against reference images (tests/render/cornell_box_test.cpp,
#                pbrt_scenes_test.cpp) or against each other (robustness_test.cpp)
#   fuzz         the fuzz targets' seed corpora, one test per file (fuzz/corpus/)
#   statistical  chi-square tests of samplers and pdfs, convergence rates, furnace tests and
#                Monte Carlo estimates checked against closed forms or against each other
#   unit         everything else: deterministic values, errors, round trips
set(LUMIS_TEST_PATTERNS_image "CornellBox.*:*PbrtSceneReference.*:Robustness.*")
set(LUMIS_TEST_PATTERNS_fuzz "*Corpus/*")
set(LUMIS_TEST_PATTERNS_statistical
    "*.*Chi2*:*Furnace*:*.*Unbiased*:*.*Beats*:*.*Falls*:*.*Estimate*:*.*Converge*"
    ":*.*LowerVariance*:*.*LessVariance*:*.*VarianceRanks*:*.*LowersItsVariance*"
    ":*.*VariancesFall*:*.*FollowPmf*:*.*ByTheirPdf*:*.*ByItsPdf*:*.*Calibrated*"
    ":*.*AtLeastAsGood*:*.*MatchTheClosedForm*:*.*MatchesTheClosedForm*"
    ":Convergence.*:QmcConvergence.*:SamplerRates.*:SphereHarness.*:DiskHarness.*"
    ":EnvironmentRender.*:LayeredConsistency/*:LayeredAnalogWalk.*:LayeredRender.*"
    ":LayeredExitWeight.*:LayeredReciprocity.*:BlinnPhong.Albedo*")
string(JOIN "" LUMIS_TEST_PATTERNS_statistical ${LUMIS_TEST_PATTERNS_statistical})
set(LUMIS_TEST_TIMEOUT_unit 60)
set(LUMIS_TEST_TIMEOUT_fuzz 60)
set(LUMIS_TEST_TIMEOUT_statistical 300)
set(LUMIS_TEST_TIMEOUT_image 600)
# The kinds in the order they claim a test: a test matching image and statistical is an image test.
set(LUMIS_TEST_KINDS image fuzz statistical)
set(LUMIS_SANITIZE_SLOWDOWN 5)
if(LUMIS_SANITIZE)
  set_property(DIRECTORY PROPERTY LABELS sanitize)
  foreach(kind unit ${LUMIS_TEST_KINDS})
    math(EXPR LUMIS_TEST_TIMEOUT_${kind} "${LUMIS_TEST_TIMEOUT_${kind}} * ${LUMIS_SANITIZE_SLOWDOWN}")
  endforeach()
endif()

# lumis_discover_tests(<target>): gtest_discover_tests once per kind, each with its filter.
function(lumis_discover_tests target)
  set(claimed "")
  foreach(kind ${LUMIS_TEST_KINDS})
    set(filter "${LUMIS_TEST_PATTERNS_${kind}}")
    if(claimed)
      string(APPEND filter "-${claimed}")
      string(APPEND claimed ":")
    endif()
    string(APPEND claimed "${LUMIS_TEST_PATTERNS_${kind}}")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
                         PROPERTIES LABELS ${kind} TIMEOUT ${LUMIS_TEST_TIMEOUT_${kind}})
  endforeach()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${claimed}"
                       PROPERTIES LABELS unit TIMEOUT ${LUMIS_TEST_TIMEOUT_unit})
endfunction()

foreach(layer ${LUMIS_LAYERS} apps)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${layer}/*_test.cpp)
  if(layer_sources)
    if(NOT DEFINED LUMIS_TEST_LINKS_${layer})
      message(FATAL_ERROR "tests/${layer}: say in tests/CMakeLists.txt what its tests link")
    endif()
    add_executable(test_${layer} ${layer_sources})
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(test_${layer} PRIVATE ${LUMIS_TEST_LINKS_${layer}}
                          GTest::gtest GTest::gtest_main)
    if(LUMIS_SANITIZE)
      # The sanitizer runtime of g++ 12 misreads some of glibc's dynamic TLS blocks (the ones
      # at 16 bytes past a page boundary, which it takes for glibc 2.19's header) and then
      # LeakSanitizer crashes at exit scanning a garbage range, in about one run in five of
      # test_scene. Libraries loaded at start-up have static TLS, so the sanitized tests load
      # OpenImageIO (and the libraries it pulls in) then, rather than through the plugin's
      # dlopen; leak checking keeps scanning every thread's TLS.
      target_link_libraries(test_${layer} PRIVATE -Wl,--no-as-needed OpenImageIO::OpenImageIO
                            -Wl,--as-needed)
    endif()
    target_compile_definitions(test_${layer} PRIVATE
      LUMIS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
      LUMIS_FUZZ_CORPUS_DIR="${CMAKE_SOURCE_DIR}/fuzz/corpus")
    lumis_discover_tests(test_${layer})
  endif()
endforeach()

# Only the apps tests run the CLI, so only they know its path and wait for it to be built.
target_compile_definitions(test_apps PRIVATE LUMIS_CLI_PATH="$<TARGET_FILE:lumis_cli>"
  LUMIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # The report page's browser test (report_cli_test.cpp): node, and the npm install that holds
  # playwright-core (cmake/lumis_report.cmake).
  LUMIS_NODE_PATH="${LUMIS_NODE}" LUMIS_REPORT_NODE_MODULES="${LUMIS_REPORT_NODE_MODULES}")
add_dependencies(test_apps lumis_cli)

# The allocation counter (apps/lumis/allocation_counter.cpp) replaces the global operator new of
# the executable that links it. test_apps otherwise runs the CLI as a child process and links no
# apps/ sources, so it compiles that one file itself to test it in-process; its other tests then
# run on the replaced operator new too, which only forwards to malloc and free.
target_sources(test_apps PRIVATE ${CMAKE_SOURCE_DIR}/apps/lumis/allocation_counter.cpp)
target_include_directories(test_apps PRIVATE ${CMAKE_SOURCE_DIR}/apps/lumis)
# The study's numbers (study_metrics.h) are also tested in-process, on runs made up to order.
target_link_libraries(test_apps PRIVATE lumis_study)

# The layering rule itself: no #include up a layer or sideways, no Embree outside geometry/*.cpp.
# It reads the sources, so it needs no build and runs in well under a second.
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DLUMIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layering PROPERTIES LABELS unit TIMEOUT ${LUMIS_TEST_TIMEOUT_unit})
