# C++ unit tests (GoogleTest from Debian's googletest/libgtest-dev), run by ctest; pytest calls ctest.
find_package(GTest REQUIRED)
add_executable(test_dem_host test_dem_host.cpp)
target_compile_options(test_dem_host PRIVATE ${FILTRATION_WARNINGS})
target_link_libraries(test_dem_host PRIVATE filtration_dem_host GTest::gtest)
add_test(NAME dem_host COMMAND test_dem_host)

add_executable(test_drag_laws test_drag_laws.cpp)
target_compile_options(test_drag_laws PRIVATE ${FILTRATION_WARNINGS})
target_include_directories(test_drag_laws PRIVATE ${PROJECT_SOURCE_DIR}/coupling/core)
target_link_libraries(test_drag_laws PRIVATE GTest::gtest GTest::gtest_main)
add_test(NAME drag_laws COMMAND test_drag_laws)

add_executable(test_auxiliary_points test_auxiliary_points.cpp)
target_compile_options(test_auxiliary_points PRIVATE ${FILTRATION_WARNINGS})
target_include_directories(test_auxiliary_points PRIVATE ${PROJECT_SOURCE_DIR}/coupling/core)
target_link_libraries(test_auxiliary_points PRIVATE GTest::gtest GTest::gtest_main)
add_test(NAME auxiliary_points COMMAND test_auxiliary_points)

add_executable(test_exchange test_exchange.cpp)
target_compile_options(test_exchange PRIVATE ${FILTRATION_WARNINGS})
target_include_directories(test_exchange PRIVATE ${PROJECT_SOURCE_DIR}/coupling/core)
target_link_libraries(test_exchange PRIVATE GTest::gtest GTest::gtest_main)
add_test(NAME exchange COMMAND test_exchange)
