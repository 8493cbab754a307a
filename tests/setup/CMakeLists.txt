# The set-up a newcomer meets: package lists by purpose (scripts/deps.sh), the dataset slices cut from full
# downloads (scripts/data/cut-slices.py), and tests that skip, naming their data, when it is absent.
add_test(NAME setup:deps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deps.sh ${CMAKE_SOURCE_DIR})
add_test(NAME setup:cut-slices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cut_slices.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(setup:cut-slices PROPERTIES SKIP_RETURN_CODE 77)
if(TARGET test_datasets)
  add_test(NAME setup:data-skip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_data_skip.sh $<TARGET_FILE:test_datasets>)
endif()
add_test(NAME setup:doc-images COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_images.py ${CMAKE_SOURCE_DIR})
