specula_module(core
  SOURCES image_io.cpp atomic_file.cpp malloc_tuning.cpp printable_line.cpp measurement.cpp whole_file.cpp content_hash.cpp cache_folder.cpp
  DEPS OpenImageIO::OpenImageIO fmt::fmt)
