find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)

# One executable per area; each registered with CTest, linked with the lowest layer it needs (LIBS; the
# command line by default): a test of the foundation's headers (interval/, quadrature/, autodiff/, roots/)
# links diskcert_foundation alone, so that a change in one of those headers rebuilds that test and not
# the model (the mutation run rebuilds a mutant's own test first).
function(diskcert_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  if(NOT T_LIBS)
    set(T_LIBS diskcert_cli)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK DISKCERT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${name} COMMAND ${name} --log_level=message)
endfunction()

diskcert_test(test_interval LIBS diskcert_foundation)
diskcert_test(test_itf1788 LIBS diskcert_foundation)
diskcert_test(test_quadrature LIBS diskcert_foundation)
diskcert_test(test_model)
diskcert_test(test_containment)
diskcert_test(test_cli)
diskcert_test(test_certify)
diskcert_test(test_extremes)
diskcert_test(test_derivation)
diskcert_test(test_diagram)
diskcert_test(test_soundness)
diskcert_test(test_numerics LIBS diskcert_foundation)
diskcert_test(test_roots LIBS diskcert_foundation)
diskcert_test(test_check)
diskcert_test(test_check_derive)
diskcert_test(test_check_kinds)
diskcert_test(test_report)
diskcert_test(test_map)
diskcert_test(test_lie)
diskcert_test(test_tails)
diskcert_test(test_large_tail)
diskcert_test(test_large_b_plane)
diskcert_test(test_plane)
diskcert_test(test_dashed)
diskcert_test(test_regions)
diskcert_test(test_output)
diskcert_test(test_sign)
diskcert_test(test_schemas)

# The published claims, rerun on every test run (the README's test command): exit 0 means every
# claim was decided (certified or refuted); an undecided or failing proof fails the suite.
add_test(NAME prove_published_claims COMMAND diskcert prove ${CMAKE_SOURCE_DIR}/proofs --out ${CMAKE_BINARY_DIR}/reports)
set_tests_properties(prove_published_claims PROPERTIES FIXTURES_SETUP fresh_reports)
# the schemas of doc/schemas hold for every JSON file the proofs write (and for fresh outputs of every kind)
set_tests_properties(test_schemas PROPERTIES ENVIRONMENT DISKCERT_REPORTS_DIR=${CMAKE_BINARY_DIR}/reports FIXTURES_REQUIRED fresh_reports)
# The committed snapshot data/report (readable without running anything) must not be stale.
add_test(NAME report_snapshot_current
         COMMAND ${CMAKE_COMMAND} -DFRESH=${CMAKE_BINARY_DIR}/reports/claims.tsv -DSNAPSHOT=${CMAKE_SOURCE_DIR}/data/report/claims.tsv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_claims.cmake)
set_tests_properties(report_snapshot_current PROPERTIES FIXTURES_REQUIRED fresh_reports)

# The MPI driver (built when MPI was found): mpirun -n 2 against the one-process run.
if(TARGET diskcert-mpi)
  add_test(NAME mpi_plane COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_plane.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/mpi_plane_test ${MPIEXEC_EXECUTABLE})
endif()

# The layers of src/ (tests/layers.cmake): no source includes a header of a layer above its own, and the
# checker includes no search.
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# The checker alone: linked with diskcert_check and nothing above it (no search, no writer), it rechecks
# every certificate the proofs wrote.  That it links at all is the proof that the checker needs neither.
add_executable(test_checker_alone test_checker_alone.cpp)
target_link_libraries(test_checker_alone PRIVATE diskcert_check Boost::unit_test_framework)
target_compile_definitions(test_checker_alone PRIVATE BOOST_TEST_DYN_LINK)
add_test(NAME test_checker_alone COMMAND test_checker_alone --log_level=message)
set_tests_properties(test_checker_alone PROPERTIES ENVIRONMENT DISKCERT_REPORTS_DIR=${CMAKE_BINARY_DIR}/reports FIXTURES_REQUIRED fresh_reports)
