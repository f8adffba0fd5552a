include(${PROJECT_SOURCE_DIR}/cmake/CartpoleTesting.cmake)
add_subdirectory(model)
add_subdirectory(plant)
add_subdirectory(controllers)
