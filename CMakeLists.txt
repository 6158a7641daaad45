cmake_minimum_required(VERSION 3.18)
project(diskcert VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "diskcert relies on GCC's -frounding-math for directed rounding; use g++.")
endif()
# Directed rounding: without -frounding-math GCC may constant-fold or reorder floating-point
# operations across fesetround() and silently turn outward rounding into round-to-nearest.
# -ffp-contract=off forbids fused multiply-add contraction, which would change the rounding of
# a*b+c expressions that Boost.Interval evaluates under a set rounding mode.
add_compile_options(-frounding-math -ffp-contract=off -Wall -Wextra)

find_package(Boost 1.70 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_path(MPFR_INCLUDE_DIR mpfr.h REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
# The diskcert program is linked statically where the static archives exist (Debian's libmpfr-dev,
# libgmp-dev and g++ ship them): a process starts in about half the time (no dynamic loading, no
# symbol relocation), which is most of a one-point `eval`.  The tests link dynamically.
option(DISKCERT_STATIC_PROGRAM "link the diskcert program statically" ON)
find_library(MPFR_STATIC_LIBRARY libmpfr.a)
find_library(GMP_STATIC_LIBRARY libgmp.a)
add_library(diskcert_mpfr INTERFACE)
if(DISKCERT_STATIC_PROGRAM AND MPFR_STATIC_LIBRARY AND GMP_STATIC_LIBRARY)
  # the archives for a target with the property DISKCERT_STATIC (the program), the shared libraries otherwise
  target_link_libraries(diskcert_mpfr INTERFACE
    "$<IF:$<BOOL:$<TARGET_PROPERTY:DISKCERT_STATIC>>,${MPFR_STATIC_LIBRARY};${GMP_STATIC_LIBRARY},${MPFR_LIBRARY};${GMP_LIBRARY}>")
  set(DISKCERT_LINK_STATIC ON)
else()
  target_link_libraries(diskcert_mpfr INTERFACE ${MPFR_LIBRARY} ${GMP_LIBRARY})
  set(DISKCERT_LINK_STATIC OFF)
endif()

execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE DISKCERT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT DISKCERT_GIT_COMMIT)
  set(DISKCERT_GIT_COMMIT "unknown")
endif()
# whether the tree differed from the commit when the build was configured
execute_process(COMMAND git status --porcelain --untracked-files=no
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE DISKCERT_GIT_STATUS OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE DISKCERT_GIT_RESULT)
if(NOT DISKCERT_GIT_RESULT EQUAL 0)
  set(DISKCERT_GIT_DIRTY "unknown")
elseif(DISKCERT_GIT_STATUS)
  set(DISKCERT_GIT_DIRTY "modified")
else()
  set(DISKCERT_GIT_DIRTY "clean")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" DISKCERT_BUILD_TYPE_UPPER)
set(DISKCERT_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DISKCERT_BUILD_TYPE_UPPER}} -frounding-math -ffp-contract=off -std=c++20")
string(STRIP "${DISKCERT_CXX_FLAGS}" DISKCERT_CXX_FLAGS)
configure_file(src/version.hpp.in ${CMAKE_BINARY_DIR}/generated/diskcert_version.hpp @ONLY)

# The library, one static target per layer (doc/architecture.md).  Each target links only the layers
# below it, so the link graph states who may use whom; tests/layers.cmake (the test `layers`) fails when
# a source includes a header of a layer above its own.
#   foundation : interval/ (arithmetic, rounding, decimals), json/, util/; header-only autodiff/,
#                quadrature/ and roots/ (the generic decisions, branch and bound and root refinement)
#   model      : model/ (the paper's reduction, point evaluation), map/ (the exact impact map)
#   verify     : verify/ (what a certificate states, and the proof of each of its items), records/ (the
#                JSON records of derived parts), derivation/, proof/ (claims and their judgement)
#   check      : check/, the checker: links foundation, model and verify, and no search or writer
#   search     : certify/, plane/, diagram/, dashed/, regions/ (the searches that find what certificates state)
#   report     : report/ (every writer: certificates, claim reports, pages, figures)
#   programs   : cli/ (and mpi/), which parse, call and print
add_library(diskcert_foundation STATIC
  src/interval/mp_real.cpp
  src/interval/decimal.cpp
  src/interval/selftest.cpp
  src/interval/rounding.cpp
  src/json/json.cpp
  src/util/input.cpp
  src/util/output.cpp)
target_include_directories(diskcert_foundation PUBLIC src ${CMAKE_BINARY_DIR}/generated ${MPFR_INCLUDE_DIR})
target_link_libraries(diskcert_foundation PUBLIC Boost::boost Eigen3::Eigen diskcert_mpfr Threads::Threads)
target_compile_definitions(diskcert_foundation PUBLIC EIGEN_MPL2_ONLY DISKCERT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_library(diskcert_model STATIC
  src/model/evaluate.cpp
  src/model/point_eval.cpp
  src/model/curve_jet.cpp
  src/map/map_route.cpp
  src/map/simulate.cpp)
target_link_libraries(diskcert_model PUBLIC diskcert_foundation)

add_library(diskcert_verify STATIC
  src/verify/structure.cpp
  src/verify/small_b_tail.cpp
  src/verify/large_b_tail.cpp
  src/verify/large_b_plane.cpp
  src/verify/map_witness.cpp
  src/verify/plane_certificate.cpp
  src/verify/plane_chains.cpp
  src/verify/chain_box.cpp
  src/verify/dashed_box.cpp
  src/records/certify_words.cpp
  src/records/provenance.cpp
  src/records/dashed_record.cpp
  src/records/plane_record.cpp
  src/records/regions_record.cpp
  src/derivation/check_derivation.cpp
  src/proof/claim.cpp
  src/proof/claim_limits.cpp)
target_link_libraries(diskcert_verify PUBLIC diskcert_model)

# The checker: rereads a certificate alone and derives its conclusions (doc/checker.md).
add_library(diskcert_check STATIC
  src/check/checker.cpp
  src/check/check_certify.cpp
  src/check/check_eval.cpp
  src/check/check_plane.cpp
  src/check/check_diagram.cpp
  src/check/check_dashed.cpp
  src/check/check_regions.cpp
  src/check/derived.cpp
  src/check/plane_reader.cpp)
target_link_libraries(diskcert_check PUBLIC diskcert_verify)

add_library(diskcert_search STATIC
  src/certify/certify.cpp
  src/plane/plane.cpp
  src/plane/merge.cpp
  src/diagram/trace.cpp
  src/diagram/diagram.cpp
  src/dashed/dashed.cpp
  src/regions/regions.cpp)
target_link_libraries(diskcert_search PUBLIC diskcert_verify)

add_library(diskcert_report STATIC
  src/report/certificate.cpp
  src/report/claim_report.cpp
  src/report/report_index.cpp
  src/report/markdown_html.cpp
  src/report/report_summary.cpp
  src/report/svg_plot.cpp
  src/report/plane_report.cpp
  src/report/dashed_report.cpp
  src/report/regions_report.cpp
  src/report/derivation_report.cpp
  src/report/diagram_report.cpp
  src/report/simulation_report.cpp)
target_link_libraries(diskcert_report PUBLIC diskcert_search)

# Everything below the programs, for the programs and the tests that call the library.
add_library(diskcert_core INTERFACE)
target_link_libraries(diskcert_core INTERFACE diskcert_report diskcert_check)

# The command line (one file per command), for the program and the tests that run it in-process.
add_library(diskcert_cli STATIC
  src/cli/cli.cpp
  src/cli/eval.cpp
  src/cli/certify.cpp
  src/cli/check.cpp
  src/cli/prove.cpp
  src/cli/table.cpp
  src/cli/derive.cpp
  src/cli/diagram.cpp
  src/cli/dashed.cpp
  src/cli/regions.cpp
  src/cli/physical.cpp
  src/cli/simulate.cpp
  src/cli/plane.cpp
  src/cli/bench.cpp
  src/cli/bench_error.cpp
  src/cli/bench_extremes.cpp)
target_link_libraries(diskcert_cli PUBLIC diskcert_core)

add_executable(diskcert src/cli/main.cpp)
target_link_libraries(diskcert PRIVATE diskcert_cli)
if(DISKCERT_LINK_STATIC)
  set_target_properties(diskcert PROPERTIES DISKCERT_STATIC ON POSITION_INDEPENDENT_CODE OFF)
  target_link_options(diskcert PRIVATE -static -no-pie)
endif()

# The MPI driver of `diskcert plane` (src/mpi/): built when an MPI library is found (Debian's
# libopenmpi-dev), linked dynamically (MPI libraries are not meant to be linked statically).
# `mpirun -n K diskcert plane ...` starts diskcert, which executes diskcert-mpi beside it.
option(DISKCERT_MPI "build the MPI driver diskcert-mpi when MPI is found" ON)
if(DISKCERT_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  add_executable(diskcert-mpi src/mpi/mpi_main.cpp src/mpi/plane_driver.cpp)
  target_link_libraries(diskcert-mpi PRIVATE diskcert_cli MPI::MPI_CXX)
  message(STATUS "diskcert: MPI ${MPI_CXX_VERSION} found, building diskcert-mpi")
else()
  message(STATUS "diskcert: no MPI found, diskcert-mpi not built (plane tiles run through any scheduler with --tiles N --tile I)")
endif()

# `programs`: what the main job runs (the README's first command builds only this): diskcert and, where
# MPI was found, diskcert-mpi.  The tests are built by the second command.
add_custom_target(programs)
add_dependencies(programs diskcert)
if(TARGET diskcert-mpi)
  add_dependencies(programs diskcert-mpi)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
