# sw/ as the targets run it: a cross build (toolchain files in measure/toolchains/) of
# sw/, its unit tests and a reference run, linked statically for qemu-user.
# scripts/build.sh configures one per target in build/cross-TARGET; the host build's
# ctest label `arm` runs them under QEMU.
cmake_minimum_required(VERSION 3.16)
project(cosim_sw_cross LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O2, as the first document states its build; no float contraction, as the host build
# (so that outputs compare exactly).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()
set(top ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Header-only pieces from the host's Debian packages, which hold no binaries.
set(shim ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${shim})
file(CREATE_LINK /usr/include/fmt ${shim}/fmt SYMBOLIC)
file(CREATE_LINK /usr/include/eigen3/Eigen ${shim}/Eigen SYMBOLIC)
add_compile_options(-ffp-contract=off -Wall -Wno-psabi)
add_compile_definitions(FMT_HEADER_ONLY)
include_directories(${top} ${shim})
add_link_options(-static)

file(CREATE_LINK /usr/include/libsvm ${shim}/libsvm SYMBOLIC)
file(GLOB sw_sources CONFIGURE_DEPENDS ${top}/sw/*.cpp)
# LIBSVM for the recognition's svm_predict: Debian's libsvm-dev holds the host's build
# only, so its svm.cpp is compiled here from the same version's Debian source package,
# which scripts/setup.sh fetches (apt-get source) into build/third_party/libsvm/.
set(COSIM_LIBSVM_SOURCE ${top}/build/third_party/libsvm/svm.cpp CACHE FILEPATH "LIBSVM's svm.cpp (Debian source)")
if(NOT EXISTS ${COSIM_LIBSVM_SOURCE})
  message(FATAL_ERROR "no ${COSIM_LIBSVM_SOURCE}: scripts/setup.sh fetches LIBSVM's Debian source")
endif()
add_library(sw STATIC ${sw_sources} ${COSIM_LIBSVM_SOURCE})

set(gtest_root /usr/src/googletest/googletest)
add_library(gtest_cross STATIC ${gtest_root}/src/gtest-all.cc ${gtest_root}/src/gtest_main.cc)
target_include_directories(gtest_cross PUBLIC ${gtest_root}/include PRIVATE ${gtest_root})
find_package(Threads REQUIRED)
target_link_libraries(gtest_cross PUBLIC Threads::Threads)

# sw/'s unit tests: the ones that need nothing but sw/.
add_executable(sw_tests ${top}/tests/edt_test.cpp ${top}/tests/pointcloud_test.cpp ${top}/tests/scans_test.cpp
                        ${top}/tests/segmentation_test.cpp ${top}/tests/slam_test.cpp)
target_link_libraries(sw_tests PRIVATE sw gtest_cross)
target_compile_definitions(sw_tests PRIVATE COSIM_SHARED_DATA="${top}/../shared/data")

add_executable(sw_reference_run ${top}/measure/sw_reference_run.cpp)
target_link_libraries(sw_reference_run PRIVATE sw)
target_compile_definitions(sw_reference_run PRIVATE COSIM_RECOGNITION_MODEL="${top}/configs/recognition/kitti-1m")
