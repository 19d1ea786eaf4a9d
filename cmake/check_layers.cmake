# Layering check: fails on an #include that goes up a layer or sideways between side-by-side
# layers, and on an Embree include outside src/lumis/geometry/*.cpp.
#
#   cmake [-DLUMIS_SOURCE_DIR=<repo>] -P cmake/check_layers.cmake
#
# Registered as the CTest test `layering` (tests/CMakeLists.txt). It prints every violation as
# `file:line: error: message` (the compiler's format, so editors jump to it) and exits non-zero if
# there is any. CMake in script mode, not Python, so that the check needs nothing the build does
# not already need.
#
# Why a check on top of the per-layer targets: linking a layer's target to the layers below it
# catches a call into a higher layer only when it needs a symbol from a .cpp; every layer shares
# the include directory src/, so an upward include of inline or header-only code (vec.h, a
# template, samplers/) compiles and links. Only reading the #include lines catches those.
#
# Rules, with the table in cmake/lumis_layers.cmake (shared with the build):
#   1. A file in src/lumis/<L>/ may include "lumis/<M>/..." only if M is L or M is listed in
#      LUMIS_LAYER_ALLOWS_<L>. apps/lumis/, python/ (the Python module) and bench/ count as
#      layer "apps". A test in tests/<L>/ counts as layer L (a layer's tests build without the
#      layers after it); the helpers in tests/stats/ count as "sampling" (their users are the
#      tests of sampling and above) and tests/support/ as "math" (used by every test).
#   2. An include of "lumis/<M>/..." where M is no known layer, a file in a folder of src/lumis/
#      or tests/ that the table does not know, and a relative include that climbs out of its
#      folder ("../x.h", which would hide the layer) are violations too.
#   3. Embree headers (embree3/..., embree4/...) may be included only by .cpp files under
#      src/lumis/geometry/ and by the tests in tests/geometry/. A header in geometry/ must not
#      include them either: it would hand Embree to every layer above.
#
# Limits: it reads #include lines that start a line (after blanks); a #include written inside a
# /* block comment */ is read as an include, and an include produced by a macro is not seen.

cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED LUMIS_SOURCE_DIR)
  get_filename_component(LUMIS_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
include("${LUMIS_SOURCE_DIR}/cmake/lumis_layers.cmake")

set(known_layers ${LUMIS_LAYERS} apps)
set(violations 0)

# Report one violation. A macro, so that it can count in the caller's scope.
macro(lumis_violation file line text)
  message("${file}:${line}: error: ${text}")
  math(EXPR violations "${violations} + 1")
endmacro()

# The layer a file (path relative to the repository) belongs to, or "" if none; the rules in the
# header of this file.
function(lumis_layer_of rel out)
  set(layer "")
  if(rel MATCHES "^src/lumis/([^/]+)/")
    set(layer "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^(apps/lumis|python|bench)/")
    set(layer apps)
  elseif(rel MATCHES "^tests/stats/")
    set(layer sampling)
  elseif(rel MATCHES "^tests/support/")
    set(layer math)
  elseif(rel MATCHES "^tests/([^/]+)/")
    set(layer "${CMAKE_MATCH_1}")
  endif()
  if(NOT layer IN_LIST known_layers)
    set(layer "")
  endif()
  set(${out} "${layer}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files RELATIVE "${LUMIS_SOURCE_DIR}"
     "${LUMIS_SOURCE_DIR}/src/lumis/*" "${LUMIS_SOURCE_DIR}/apps/lumis/*"
     "${LUMIS_SOURCE_DIR}/python/*" "${LUMIS_SOURCE_DIR}/tests/*" "${LUMIS_SOURCE_DIR}/bench/*")
list(FILTER files INCLUDE REGEX "\\.(h|hh|hpp|hxx|inl|ipp|c|cc|cpp|cxx)$")
list(SORT files)
if(NOT files)
  message(FATAL_ERROR "check_layers: no sources found under ${LUMIS_SOURCE_DIR}")
endif()

foreach(rel IN LISTS files)
  lumis_layer_of("${rel}" layer)
  if(layer STREQUAL "")
    lumis_violation("${rel}" 1 "this folder is no layer of cmake/lumis_layers.cmake; add it there")
    continue()
  endif()
  set(allowed ${layer} ${LUMIS_LAYER_ALLOWS_${layer}})
  set(embree_ok FALSE)
  if(rel MATCHES "^src/lumis/geometry/.*\\.(c|cc|cpp|cxx)$" OR rel MATCHES "^tests/geometry/")
    set(embree_ok TRUE)
  endif()

  # Split the file into lines, keeping empty ones so that the index is the line number. ';' is
  # CMake's list separator and '[', ']' and '\' change how a list splits, so they are replaced by
  # placeholders first; the rules below never need them.
  file(READ "${LUMIS_SOURCE_DIR}/${rel}" text)
  string(REPLACE "\r" "" text "${text}")
  string(REPLACE "\\" "<bs>" text "${text}")
  string(REPLACE ";" "<sc>" text "${text}")
  string(REPLACE "[" "<lb>" text "${text}")
  string(REPLACE "]" "<rb>" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")

  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      continue()
    endif()
    set(path "${CMAKE_MATCH_1}")

    if(path MATCHES "^lumis/([^/]+)/")
      set(target "${CMAKE_MATCH_1}")
      if(NOT target IN_LIST known_layers OR target STREQUAL "apps")
        lumis_violation("${rel}" ${number}
                        "#include \"${path}\": \"${target}\" is no library layer of lumis")
      elseif(NOT target IN_LIST allowed)
        list(FIND known_layers ${layer} from)
        list(FIND known_layers ${target} to)
        if(to GREATER from)
          set(kind "goes up a layer")
        else()
          set(kind "goes sideways (side-by-side layers include none of each other)")
        endif()
        string(REPLACE ";" " " allowed_text "${LUMIS_LAYER_ALLOWS_${layer}}")
        if(allowed_text STREQUAL "")
          set(allowed_text "none")
        endif()
        lumis_violation("${rel}" ${number}
          "#include \"${path}\" ${kind}: layer '${layer}' may not include '${target}' (may include: ${allowed_text})")
      endif()
    elseif(path MATCHES "(^|/)\\.\\./")
      lumis_violation("${rel}" ${number}
                      "#include \"${path}\": a relative include out of its folder hides the layer; write \"lumis/<layer>/...\"")
    endif()

    if(path MATCHES "^embree[0-9]*/" AND NOT embree_ok)
      lumis_violation("${rel}" ${number}
        "#include <${path}>: Embree may be included only by src/lumis/geometry/*.cpp (and tests/geometry); wrap it in geometry/ instead")
    endif()
  endforeach()
endforeach()

list(LENGTH files checked)
if(violations GREATER 0)
  message(FATAL_ERROR "check_layers: ${violations} layering violation(s) in ${checked} files; the rules are in cmake/lumis_layers.cmake")
endif()
message(STATUS "check_layers: ${checked} files, no layering violation")
