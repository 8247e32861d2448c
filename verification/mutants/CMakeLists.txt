# ./vv mutate: planted-defect testing of the suite (README.md). Not a case of any tier: it runs
# the quick tier once per mutant. Its list and parsing are checked in the quick tier (unit tests).
# The runner does not link the solver library (only its results writer), so it builds while the
# solver does not and no mutant of the solver reaches the runner itself.
add_library(vv_mutants STATIC mutant_list.cpp ctest_output.cpp)
target_include_directories(vv_mutants PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(vv_mutants PUBLIC tomlplusplus::tomlplusplus PRIVATE vv_warnings)

add_executable(vv_mutate vv_mutate.cpp ${PROJECT_SOURCE_DIR}/solver/io/results.cpp
               ${PROJECT_SOURCE_DIR}/solver/io/atomic_file.cpp ${PROJECT_SOURCE_DIR}/solver/scene/cfl_override.cpp
               ${PROJECT_SOURCE_DIR}/solver/scene/range.cpp)
target_link_libraries(vv_mutate PRIVATE vv_mutants vv_reportlib nlohmann_json::nlohmann_json vv_warnings)

# Label mutate_runner: `./vv mutate` leaves these out of the runs it makes, since in its scratch tree
# one mutated file no longer matches the list by design.
vv_add_unit(vv_mutants_tests mutants_test.cpp LABELS mutate_runner)
target_link_libraries(vv_mutants_tests PRIVATE vv_mutants)
target_compile_definitions(vv_mutants_tests PRIVATE VV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
