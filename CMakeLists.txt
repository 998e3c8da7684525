cmake_minimum_required(VERSION 3.22)
project(amosclimb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(AMOSCLIMB_WERROR "treat warnings as errors" OFF)
option(AMOSCLIMB_SANITIZE "build with address and undefined-behaviour sanitizers" OFF)
option(AMOSCLIMB_TESTS "build the test suite" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)

function(amosclimb_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(AMOSCLIMB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(AMOSCLIMB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "src/cli/")
add_library(amosclimb_core STATIC ${CORE_SOURCES})
target_include_directories(amosclimb_core PUBLIC include)
target_include_directories(amosclimb_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(amosclimb_core PUBLIC AMOSCLIMB_VERSION="${PROJECT_VERSION}"
  PRIVATE dDOUBLE)
target_link_libraries(amosclimb_core
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::ODE PkgConfig::OSMESA PkgConfig::TINYXML ${urdfdom_LIBRARIES}
          yaml-cpp nlohmann_json::nlohmann_json PNG::PNG)
amosclimb_warnings(amosclimb_core)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(amosclimb ${CLI_SOURCES})
target_link_libraries(amosclimb PRIVATE amosclimb_core CLI11::CLI11)
amosclimb_warnings(amosclimb)

if(AMOSCLIMB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
