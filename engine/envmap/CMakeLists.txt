specula_module(envmap
  SOURCES mapping.cpp map_directions.cpp cylindrical.cpp disc.cpp cube.cpp dual_paraboloid.cpp equirect.cpp
          octahedral.cpp env_map.cpp sweep.cpp stats.cpp resample.cpp envmap_io.cpp legend.cpp error_map.cpp view_dependence.cpp
  DEPS specula::core glm::glm TBB::tbb fmt::fmt)
