# libfuzzer targets (clang only): configure with -DAMOSCLIMB_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
foreach(target urdf scenario set experiment record baseline trial_ode trial_mujoco summary resume)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE amosclimb_core)
  target_compile_definitions(fuzz_${target} PRIVATE AMOSCLIMB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
