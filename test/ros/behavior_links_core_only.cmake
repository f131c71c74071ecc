# Copyright 2026 trench_finder developers. Apache-2.0.
#
# ctest ros_behavior_links_core_only (CMakeLists.txt, ROS section): the behavior node
# (trench_finder_behavior) and its library (trench_finder_ros) link the core and the config
# layer only. Fails when
#   - ldd lists a simulator, mission, evaluation or OpenCV library among their shared-library
#     dependencies (direct or transitive), or
#   - nm finds a symbol of the simulator (trench_finder::sim::), the mission layer
#     (trench_finder::mission::), the evaluation layer (trench_finder::eval::) or OpenCV (cv::)
#     in them, defined or referenced.
# The simulator node (SIM) is the control: it must show both, or the check proves nothing.
# Usage: cmake -DBEHAVIOR=<exe> -DBEHAVIOR_LIB=<lib> -DSIM=<exe> -P behavior_links_core_only.cmake

foreach(v BEHAVIOR BEHAVIOR_LIB SIM)
  if(NOT EXISTS "${${v}}")
    message(FATAL_ERROR "${v}: no such file '${${v}}'")
  endif()
endforeach()
find_program(LDD ldd REQUIRED)
find_program(NM nm REQUIRED)

set(BAD_LIBS "(libtrench_finder_sim|libtrench_finder_mission|libtrench_finder_eval|libtrench_finder_ros_sim|libopencv_)[^ \t\n]*")
set(BAD_SYMBOLS "(trench_finder::(sim|mission|eval)::|[^_a-zA-Z0-9]cv::)[^ \t\n(]*")

# Sets ${out_libs} to the offending libraries ldd lists, ${out_syms} to the first offending
# symbols nm shows (demangled, the dynamic table and, when not stripped, the full one).
function(scan file out_libs out_syms)
  execute_process(COMMAND ${LDD} ${file} OUTPUT_VARIABLE ldd_out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${file} failed (${rc})")
  endif()
  string(REGEX MATCHALL "${BAD_LIBS}" libs "${ldd_out}")
  list(REMOVE_DUPLICATES libs)
  execute_process(COMMAND ${NM} -C -D ${file} OUTPUT_VARIABLE dyn RESULT_VARIABLE rc1)
  execute_process(COMMAND ${NM} -C ${file} OUTPUT_VARIABLE full ERROR_QUIET)
  if(NOT rc1 EQUAL 0)
    message(FATAL_ERROR "nm -D ${file} failed (${rc1})")
  endif()
  string(REGEX MATCHALL "${BAD_SYMBOLS}" syms " ${dyn}\n${full}")
  list(REMOVE_DUPLICATES syms)
  list(LENGTH syms n)
  if(n GREATER 5)
    list(SUBLIST syms 0 5 syms)
    list(APPEND syms "... (${n} in all)")
  endif()
  set(${out_libs} "${libs}" PARENT_SCOPE)
  set(${out_syms} "${syms}" PARENT_SCOPE)
endfunction()

set(failed OFF)
foreach(f ${BEHAVIOR} ${BEHAVIOR_LIB})
  scan(${f} libs syms)
  if(libs OR syms)
    message(SEND_ERROR "${f} links simulator / mission / OpenCV code:\n  libraries: ${libs}\n"
                       "  symbols: ${syms}")
    set(failed ON)
  else()
    message(STATUS "ok: ${f}: no simulator, mission or OpenCV library or symbol")
  endif()
endforeach()

scan(${SIM} libs syms)
if(NOT libs OR NOT syms)
  message(SEND_ERROR "control failed: ${SIM} should show the mission libraries and symbols "
                     "(libraries: '${libs}', symbols: '${syms}'); the check is broken")
  set(failed ON)
else()
  message(STATUS "control: ${SIM} links ${libs}")
endif()
if(failed)
  message(FATAL_ERROR "ros_behavior_links_core_only failed")
endif()
