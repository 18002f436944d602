file(GLOB FLOATSPH_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(floatsph_sph STATIC ${FLOATSPH_SPH_SOURCES})
target_link_libraries(floatsph_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
