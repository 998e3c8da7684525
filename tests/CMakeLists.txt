find_package(GTest REQUIRED)
include(GoogleTest)

# one test binary per source folder; each test file is a suite
function(amosclimb_test name)  # ARGN: its labels
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "(climb|mirror)_test.cpp$")
  amosclimb_test_binary(test_${name} ${sources})
  gtest_discover_tests(test_${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  amosclimb_label_discovered(test_${name} ${ARGN} sanitize)
endfunction()

# labels for a binary's discovered tests. gtest_discover_tests' PROPERTIES flattens a list
# value (LABELS "a;b" would set a label a and a property b), so a ctest include file, read
# after the discovered list, sets them
function(amosclimb_label_discovered target)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  string(JOIN ";" labels ${ARGN})
  file(WRITE ${script} "if(DEFINED ${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} "
                       "PROPERTIES LABELS \"${labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# test code compiles without optimisation, whatever the build type: it checks, the library it
# calls does the work (and keeps the build's flags). a quarter less CPU for the tests' build
function(amosclimb_test_code target)
  target_compile_options(${target} PRIVATE -O0)
endfunction()

# the shared support files (paths, scenes, recorded traces, golden files), compiled once
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(amosclimb_test_support STATIC ${support_sources})
target_include_directories(amosclimb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                           ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(amosclimb_test_support PUBLIC
  AMOSCLIMB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AMOSCLIMB_BINARY="$<TARGET_FILE:amosclimb>")
target_link_libraries(amosclimb_test_support PUBLIC amosclimb_core GTest::gtest
                      nlohmann_json::nlohmann_json)
amosclimb_warnings(amosclimb_test_support)
amosclimb_test_code(amosclimb_test_support)

# a test binary with the shared support files
function(amosclimb_test_binary target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE amosclimb_test_support GTest::gtest_main)
  if(target STREQUAL "test_render")
    target_link_libraries(${target} PRIVATE amosclimb_render)
  endif()
  add_dependencies(${target} amosclimb)
  amosclimb_warnings(${target})
  amosclimb_test_code(${target})
endfunction()

# labels: unit (no physics beyond a few steps: the fast stage), physics (short simulations),
# slow (long climbs and sweeps), golden (exact stored results), sanitize (run under asan/ubsan)
foreach(folder model sensors control cli render terrain config)
  amosclimb_test(${folder} unit)
endforeach()
foreach(folder world experiment)
  amosclimb_test(${folder} physics)
endforeach()

# controller plug-ins for the registry's tests (tests/data/controllers/test_plugin.cpp)
foreach(mode 0 1 2 3 4 5)
  add_library(test_plugin_${mode} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/data/controllers/test_plugin.cpp)
  target_compile_definitions(test_plugin_${mode} PRIVATE TEST_PLUGIN_MODE=${mode})
  target_include_directories(test_plugin_${mode} PRIVATE ${CMAKE_SOURCE_DIR}/include)
  # UNITY_BUILD OFF: the plug-in macro's types must sit in the main file, as in a user's build
  set_target_properties(test_plugin_${mode} PROPERTIES PREFIX "" UNITY_BUILD OFF
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
  amosclimb_warnings(test_plugin_${mode})
  add_dependencies(test_cli test_plugin_${mode})
endforeach()
target_compile_definitions(test_cli PRIVATE
                           AMOSCLIMB_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
if(TARGET amosclimb_python)
  add_dependencies(test_cli amosclimb_python)
endif()

# the long tests (label slow) and the benchmarks; a sanitizer build leaves them out
if(AMOSCLIMB_SLOW_TESTS)
  # the 13 cm climb: one process per engine, so its trace is simulated once and all the fig. 5
  # checks and the golden end state read it (a discovered test per case would simulate it 7x)
  amosclimb_test_binary(test_climb ${CMAKE_CURRENT_SOURCE_DIR}/experiment/climb_test.cpp)
  foreach(engine ode mujoco)
    add_test(NAME climb_13cm_${engine} COMMAND test_climb --gtest_filter=*Climb13cm.*/${engine}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(climb_13cm_${engine} PROPERTIES LABELS "physics;slow;golden"
                         TIMEOUT 600)
  endforeach()

  # the mirror test: two 60 s walks per engine
  amosclimb_test_binary(test_mirror ${CMAKE_CURRENT_SOURCE_DIR}/experiment/mirror_test.cpp)
  foreach(engine ode mujoco)
    add_test(NAME mirror_walk_${engine} COMMAND test_mirror --gtest_filter=*Mirror.*/${engine}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(mirror_walk_${engine} PROPERTIES LABELS "physics;slow" TIMEOUT 900)
  endforeach()
endif()

# the slurm job array end to end on a throwaway one-node cluster; skipped without slurm/munge
add_test(NAME slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:amosclimb>)
set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS "slurm;slow")

# the success-rate regression: a reduced sweep (9 and 13 cm x 5 trials), run once, then judged
# two ways: `check`'s binomial test (the statistical gate) and the golden summary (exact)
function(amosclimb_sweep_test name experiment baseline)
  set(skip "")
  if(name MATCHES "mujoco")
    set(skip "'$<TARGET_FILE:amosclimb>' --version | grep -q mujoco || exit 77; ")
  endif()
  add_test(NAME ${name}_run
    COMMAND sh -c "${skip}rm -rf ${name} && '$<TARGET_FILE:amosclimb>' sweep '${CMAKE_SOURCE_DIR}/experiments/${experiment}.yaml' --out ${name} --quiet"
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${name}_run PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                       FIXTURES_SETUP ${name} LABELS "physics;slow")
  if(baseline)
    add_test(NAME ${name}_regression
      COMMAND sh -c "${skip}'$<TARGET_FILE:amosclimb>' check ${name}/summary.json '${CMAKE_SOURCE_DIR}/experiments/baselines/${baseline}.yaml'"
      WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${name}_regression PROPERTIES FIXTURES_REQUIRED ${name}
                         SKIP_RETURN_CODE 77 LABELS "physics;slow")
  endif()
  add_test(NAME golden_${name}
    COMMAND sh -c "${skip}diff -u '${CMAKE_SOURCE_DIR}/tests/golden/${name}_summary.json' ${name}/summary.json"
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(golden_${name} PROPERTIES FIXTURES_REQUIRED ${name} SKIP_RETURN_CODE 77
                       LABELS "physics;slow;golden")
endfunction()
if(AMOSCLIMB_SLOW_TESTS)
  amosclimb_sweep_test(ci_sweep ci_sweep ci_sweep)
  # and a small sweep in the second engine (skipped where the build has no mujoco)
  amosclimb_sweep_test(ci_sweep_mujoco ci_sweep_mujoco ci_sweep_mujoco)
  # the paper sweep itself (5 heights x 20), exact: its statistics are scripts/benchmark.sh's
  amosclimb_sweep_test(paper_sweep paper_sweep "")
endif()

# the install is relocatable: no build or source path compiled in (tests/install/install_test.sh)
add_test(NAME install_relocatable
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(install_relocatable PROPERTIES TIMEOUT 600 LABELS physics)

# the python api (python/tests), with the package of this build
if(TARGET _amosclimb)
  add_test(NAME python_api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python_api PROPERTIES TIMEOUT 300 LABELS physics ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/lib/amosclimb/python;AMOSCLIMB_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()

# benchmarks: built, never run by ctest (scripts/benchmark.sh and the README name them)
if(AMOSCLIMB_SLOW_TESTS)
  add_executable(bench_results ${CMAKE_CURRENT_SOURCE_DIR}/bench/results_bench.cpp)
  target_link_libraries(bench_results PRIVATE amosclimb_core)
  amosclimb_warnings(bench_results)
  add_executable(bench_render ${CMAKE_CURRENT_SOURCE_DIR}/bench/render_bench.cpp)
  target_link_libraries(bench_render PRIVATE amosclimb_core amosclimb_render)
  target_compile_definitions(bench_render PRIVATE AMOSCLIMB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  amosclimb_warnings(bench_render)
endif()

# the fuzz targets replayed without libfuzzer on their seeds and on every input that once
# crashed (tests/fuzz/regressions/TARGET/); the fuzzing itself is scripts/fuzz.sh
foreach(target urdf scenario set experiment record baseline trial_ode trial_mujoco summary resume)
  set(fuzz_dir ${CMAKE_SOURCE_DIR}/tests/fuzz)
  add_executable(fuzz_replay_${target} ${fuzz_dir}/fuzz_${target}.cpp ${fuzz_dir}/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE amosclimb_core)
  target_compile_definitions(fuzz_replay_${target} PRIVATE
    AMOSCLIMB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  amosclimb_warnings(fuzz_replay_${target})
  amosclimb_test_code(fuzz_replay_${target})
  set(inputs ${CMAKE_SOURCE_DIR}/models/amos2/amos2.urdf)
  if(IS_DIRECTORY ${fuzz_dir}/regressions/${target})
    list(APPEND inputs ${fuzz_dir}/regressions/${target})
  endif()
  if(IS_DIRECTORY ${fuzz_dir}/corpus/${target})
    list(APPEND inputs ${fuzz_dir}/corpus/${target})
  endif()
  # the trial targets start from the shipped scenarios
  if(target MATCHES "^trial_")
    list(APPEND inputs ${CMAKE_SOURCE_DIR}/scenarios)
  endif()
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${inputs})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "unit;sanitize")
endforeach()

# the docs: the generated reference is current, the changelog names this version, no log
# wording, one page per study (tests/docs/docs_test.sh); the quickstart's commands all run
add_test(NAME docs_current
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_test.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:amosclimb>)
set_tests_properties(docs_current PROPERTIES TIMEOUT 120 LABELS docs)
add_test(NAME docs_quickstart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/quickstart_test.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:amosclimb>)
set_tests_properties(docs_quickstart PROPERTIES TIMEOUT 300 LABELS docs)
# "write your own controller": a plug-in and a python controller built, run and scored
add_test(NAME docs_controllers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/controllers_test.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(docs_controllers PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS docs)
