add_library(mpsv_util STATIC progress.cpp load_aware_teams.cpp)
target_include_directories(mpsv_util PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mpsv_util PUBLIC fmt::fmt)
