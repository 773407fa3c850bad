# Pictures without a GPU or a simulator: RGB images and PNG files, a built-in bitmap font, plot
# axes, the Fig. 16 box plot and trajectory plots. A plot links libpng and nothing of MuJoCo or
# OSMesa.
sws_library(sim_plot
  SOURCES bitmap_font.cc box_plot.cc image.cc plot_axis.cc trajectory_plot.cc
  DEPS PNG::PNG Eigen3::Eigen stack_common)
sws_test(sim_plot_test
  SOURCES box_plot_test.cc image_test.cc trajectory_plot_test.cc
  DEPS sim_plot)
