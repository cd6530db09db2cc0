file(GLOB_RECURSE WAYMARK_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(waymark_core STATIC ${WAYMARK_CORE_SOURCES})
target_include_directories(waymark_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(waymark_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                      TBB::tbb PkgConfig::NLOPT)
# Floor plans in and installation plans out (core/io); dxflib is public because the tests read the DXF back.
target_link_libraries(waymark_core PUBLIC assimp::assimp PkgConfig::CAIRO PkgConfig::DXFLIB)
target_include_directories(waymark_core PRIVATE ${STB_INCLUDE_DIR})
