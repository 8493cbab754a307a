# Sweep tests: shell scripts over the built tools (scripts/sweep.mk, scripts/sweep/*). Each takes the bin dir.
set(SWEEP_TESTS end_to_end resume lock kill own_steps full_disk slurm)
foreach(t ${SWEEP_TESTS})
  add_test(NAME sweep:${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(sweep:${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
add_test(NAME sweep:units COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_units.py)
# The Slurm test starts its own cluster: never two at once, and not beside the other sweeps on 2 cores.
set_tests_properties(sweep:slurm PROPERTIES RUN_SERIAL TRUE)
