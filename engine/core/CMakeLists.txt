specula_module(core
  SOURCES image_io.cpp atomic_file.cpp malloc_tuning.cpp printable_line.cpp measurement.cpp whole_file.cpp content_hash.cpp cache_folder.cpp
          data_directory.cpp
  DEPS OpenImageIO::OpenImageIO fmt::fmt)
target_compile_definitions(specula_core PRIVATE SPECULA_DATA_FROM_BINDIR="${SPECULA_DATA_FROM_BINDIR}")
