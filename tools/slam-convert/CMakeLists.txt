add_executable(slam-convert main.cpp convert.cpp info.cpp kitti.cpp tum.cpp euroc.cpp uzh_fpv.cpp bags.cpp
                            synthetic.cpp export.cpp)
target_link_libraries(slam-convert PRIVATE slam_cli slam_stream slam_datasets)
