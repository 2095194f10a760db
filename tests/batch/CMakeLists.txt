# The Dask batch driver (scripts/batch/) on a LocalCluster of two worker processes; skipped
# (exit 77) where python3-dask and python3-distributed are missing.
foreach(name test_local_cluster_matches_the_whole_run test_a_worker_killed_mid_run_loses_no_tile
             test_the_bundled_forest_joins_components_across_tiles)
  add_test(NAME BatchDriver.${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_batch_driver.py
                   $<TARGET_FILE:lidarscope-cli> ${PROJECT_SOURCE_DIR} ${name})
  set_tests_properties(BatchDriver.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
