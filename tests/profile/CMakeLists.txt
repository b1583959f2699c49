# Speed-against-accuracy results (names Profile*): the Pareto front against brute force, the
# results files read back, and the gnuplot chart (needs gnuplot-nox, installed by tools/setup.sh).
specula_test(test_profile
  SOURCES pareto_test.cpp results_file_test.cpp tradeoff_plot_test.cpp
  DEPS specula_profile nlohmann_json::nlohmann_json fmt::fmt)
