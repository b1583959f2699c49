# Speed against accuracy: per-method results, their Pareto front, results files and the chart
# (drawn by gnuplot, a run-time tool: see third_party/NOTICE.md).
specula_module(profile
  SOURCES pareto.cpp results_file.cpp child_process.cpp gnuplot.cpp tradeoff_plot.cpp
  DEPS specula_core nlohmann_json::nlohmann_json fmt::fmt)
