# The compiler checked against known wrong-code bugs before anything is built with it
# (cmake/checks/). Each instruction set the build may use is checked twice, with its
# flags on the command line and inside `#pragma GCC target(...)` (how Highway builds
# the engine's dispatched kernels). A set that fails is retried with the flag that
# avoids the bug; one that still fails is left out. Sets:
#   GR_SIMD_DISABLED_TARGETS  Highway targets left out (a value for HWY_DISABLED_TARGETS)
#   GR_SIMD_KERNEL_FLAGS      extra flags for the dispatched kernels' sources
#   GR_NATIVE_EXTRA_FLAGS     extra flags for a -march=native build (GR_NATIVE=ON)

set(GR_CHECK_SOURCE ${CMAKE_CURRENT_LIST_DIR}/checks/constant_list.cpp)
set(GR_CHECK_EXPECTED "1 1 1 0 | 2")
set(GR_KNOWN_AVOIDING_FLAG -fno-tree-slp-vectorize)

# gr_check_constant_list(<out> <label> <flags> [<pragma target>]): <out> is TRUE when
# the program prints what it must, FALSE when it prints anything else or cannot run.
function(gr_check_constant_list out label flags pragma)
  set(defs "")
  if(pragma)
    set(defs "-DGR_CHECK_TARGET=\"${pragma}\"")
  endif()
  string(MAKE_C_IDENTIFIER "${label}" id)
  try_run(run_rc compile_ok ${CMAKE_BINARY_DIR}/compiler-checks/${id} ${GR_CHECK_SOURCE}
          COMPILE_DEFINITIONS ${flags} ${defs} -O3
          CMAKE_FLAGS -DCMAKE_CXX_STANDARD=17
          COMPILE_OUTPUT_VARIABLE compile_log RUN_OUTPUT_VARIABLE run_output)
  string(STRIP "${run_output}" run_output)
  if(compile_ok AND run_rc EQUAL 0 AND run_output STREQUAL GR_CHECK_EXPECTED)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
    set(GR_CHECK_LAST_OUTPUT "${run_output}" PARENT_SCOPE)
  endif()
endfunction()

# gr_check_target(<out_ok> <out_flags> <label> <flags> <pragma>): both forms pass as
# they are (flags empty) or with GR_KNOWN_AVOIDING_FLAG (flags set to it).
function(gr_check_target out_ok out_flags label flags pragma)
  set(ok TRUE)
  gr_check_constant_list(a "${label}-flags" "${flags}" "")
  if(pragma)
    gr_check_constant_list(b "${label}-pragma" "" "${pragma}")
  else()
    set(b TRUE)
  endif()
  if(a AND b)
    set(${out_ok} TRUE PARENT_SCOPE)
    set(${out_flags} "" PARENT_SCOPE)
    return()
  endif()
  set(bad "${GR_CHECK_LAST_OUTPUT}")
  gr_check_constant_list(a "${label}-flags-avoid" "${flags};${GR_KNOWN_AVOIDING_FLAG}" "")
  if(pragma)
    gr_check_constant_list(b "${label}-pragma-avoid" "${GR_KNOWN_AVOIDING_FLAG}" "${pragma}")
  endif()
  if(a AND b)
    set(${out_ok} TRUE PARENT_SCOPE)
    set(${out_flags} "${GR_KNOWN_AVOIDING_FLAG}" PARENT_SCOPE)
  else()
    set(${out_ok} FALSE PARENT_SCOPE)
    set(${out_flags} "" PARENT_SCOPE)
  endif()
  set(GR_CHECK_BAD_OUTPUT "${bad}" PARENT_SCOPE)
endfunction()

set(GR_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(GR_SIMD_DISABLED_TARGETS "")
set(GR_SIMD_KERNEL_FLAGS "")
set(GR_NATIVE_EXTRA_FLAGS "")

# The baseline every file is built for: a failure here leaves nothing safe to build.
gr_check_target(ok avoid "baseline" "" "")
if(NOT ok)
  message(FATAL_ERROR "Compiler check: ${GR_COMPILER} miscompiles a constant list at the baseline "
                      "(cmake/checks/constant_list.cpp printed '${GR_CHECK_BAD_OUTPUT}'); use another compiler.")
endif()

if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  # Highway's x86 targets (hwy/ops/set_macros-inl.h), each as flags and as its pragma.
  set(sse4_pragma "sse2,ssse3,sse4.1,sse4.2,pclmul,aes")
  set(avx2_pragma "${sse4_pragma},avx,avx2,bmi,bmi2,fma,f16c")
  set(avx512_pragma "${avx2_pragma},avx512f,avx512vl,avx512dq,avx512bw")
  set(targets "sse4:HWY_SSE4:-msse4.2 -mpclmul -maes:${sse4_pragma}"
              "avx2:HWY_AVX2:-march=x86-64-v3:${avx2_pragma}"
              "avx512:HWY_AVX3:-march=x86-64-v4:${avx512_pragma}")
  set(disabled HWY_SSSE3 HWY_AVX3_DL)  # SSSE3-only CPUs are too old to be worth a path
  set(kernel_flags "")
  foreach(t ${targets})
    string(REPLACE ":" ";" parts "${t}")
    list(GET parts 0 name)
    list(GET parts 1 hwy)
    list(GET parts 2 flags)
    list(GET parts 3 pragma)
    separate_arguments(flags)
    if(CMAKE_CROSSCOMPILING)
      list(APPEND disabled ${hwy})
      message(STATUS "Compiler check: ${name} path off (cross-compiling: the check cannot run)")
      continue()
    endif()
    gr_check_target(ok avoid "${name}" "${flags}" "${pragma}")
    if(ok AND NOT avoid)
      message(STATUS "Compiler check: ${GR_COMPILER} ${name} path built (constant lists correct)")
    elseif(ok)
      list(APPEND kernel_flags ${avoid})
      message(STATUS "Compiler check: ${GR_COMPILER} miscompiles constant lists for ${name} "
                     "(printed '${GR_CHECK_BAD_OUTPUT}'); ${name} path built with ${avoid}, which the check shows avoids it")
    else()
      list(APPEND disabled ${hwy})
      message(STATUS "Compiler check: ${GR_COMPILER} miscompiles constant lists for ${name} "
                     "(printed '${GR_CHECK_BAD_OUTPUT}'), and ${GR_KNOWN_AVOIDING_FLAG} does not avoid it; ${name} path off")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES kernel_flags)
  set(GR_SIMD_KERNEL_FLAGS ${kernel_flags})
  string(REPLACE ";" "|" GR_SIMD_DISABLED_TARGETS "${disabled}")
  set(GR_SIMD_DISABLED_TARGETS "(${GR_SIMD_DISABLED_TARGETS})")
elseif(CMAKE_CROSSCOMPILING)
  set(GR_SIMD_DISABLED_TARGETS "(~HWY_STATIC_TARGET)")
  message(STATUS "Compiler check: dispatched paths off (cross-compiling: the check cannot run)")
endif()

if(GR_NATIVE)
  gr_check_target(ok avoid "native" "-march=native" "")
  if(ok AND avoid)
    set(GR_NATIVE_EXTRA_FLAGS ${avoid})
    message(WARNING "Compiler check: ${GR_COMPILER} miscompiles constant lists at -march=native "
                    "(printed '${GR_CHECK_BAD_OUTPUT}'); every file is built with ${avoid}")
  elseif(NOT ok)
    message(FATAL_ERROR "Compiler check: ${GR_COMPILER} miscompiles constant lists at -march=native "
                        "(printed '${GR_CHECK_BAD_OUTPUT}') and ${GR_KNOWN_AVOIDING_FLAG} does not avoid it: "
                        "configure with -DGR_NATIVE=OFF")
  endif()
endif()
