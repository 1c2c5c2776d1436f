# Checks cavoid's layering: every header under include/cavoid/<area>/ and every source
# under src/<area>/ may include cavoid headers only from the areas its own area depends on.
#
#   core <- numerics <- astro <- relative <- impulsive   (the memo's kernels: box exit, propellant)
#   core, numerics, astro <- conjunction                 (conjunction data and probability; two-body
#                                                        motion for the curvilinear Nc)
#   conjunction, impulsive, relative <- avoidance        (problem, criteria, planners, sweeps)
#   electrostatic <- astro, numerics, core
#   io <- any area (the CLIs' CSV schemas); no other area includes io
#
# Usage: cmake -DROOT=<tree with include/ and src/> -P check_include_rules.cmake
# Exits non-zero, listing every violation, when a file breaks the rule.
cmake_minimum_required(VERSION 3.25)
if(NOT ROOT)
  message(FATAL_ERROR "ROOT is not set")
endif()

set(allowed_core core)
set(allowed_numerics core numerics)
set(allowed_astro core numerics astro)
set(allowed_relative core numerics astro relative)
set(allowed_conjunction core numerics astro conjunction)
set(allowed_impulsive core numerics astro relative impulsive)
set(allowed_avoidance core numerics astro relative conjunction impulsive avoidance)
set(allowed_electrostatic core numerics astro electrostatic)
set(allowed_io core numerics astro relative conjunction impulsive avoidance electrostatic io)
set(areas core numerics astro relative conjunction impulsive avoidance electrostatic io)

file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/include/cavoid/*.hpp ${ROOT}/src/*.cpp ${ROOT}/src/*.hpp)
set(violations "")
set(checked 0)
foreach(file IN LISTS files)
  if(file MATCHES "^include/cavoid/([a-z_]+)/")
    set(area ${CMAKE_MATCH_1})
  elseif(file MATCHES "^src/([a-z_]+)/")
    set(area ${CMAKE_MATCH_1})
  else()
    continue()  # the umbrella headers at include/cavoid/ include every area by design
  endif()
  if(NOT area IN_LIST areas)
    string(APPEND violations "  ${file}: '${area}' is not a known area (known: ${areas})\n")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]cavoid/")
  foreach(line IN LISTS includes)
    if(line MATCHES "cavoid/([a-z_]+)/")
      set(target ${CMAKE_MATCH_1})
    elseif(line MATCHES "cavoid/version\\.hpp")
      continue()
    elseif(line MATCHES "cavoid/([a-z_]+)\\.hpp")
      string(APPEND violations "  ${file}: includes the umbrella header cavoid/${CMAKE_MATCH_1}.hpp (include what you use)\n")
      continue()
    else()
      continue()
    endif()
    if(NOT target IN_LIST allowed_${area})
      string(APPEND violations "  ${file}: area '${area}' may not include '${target}' (${line})\n")
    endif()
  endforeach()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "no file checked under ${ROOT}: wrong ROOT?")
endif()
if(violations)
  message(FATAL_ERROR "include rule violated:\n${violations}")
endif()
message(STATUS "include rules hold for ${checked} files")
