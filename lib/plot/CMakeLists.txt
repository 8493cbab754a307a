# Figures drawn by gnuplot (run as a program: no plotting library is linked).
add_library(slam_plot STATIC gnuplot.cpp views.cpp eval_plots.cpp compare_plots.cpp)
target_link_libraries(slam_plot PUBLIC slam_eval slam_geometry)
