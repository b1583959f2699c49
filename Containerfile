# The image docs/baking.md's recipes run, `specula:latest`: Debian 12 with the packages
# tools/setup.sh installs (its list is the one source), Specula built from this checkout and
# installed in /usr/local, so `specula` is on the PATH and its shaders and bundled scenes are in
# /usr/local/share/specula.
#
#   podman build -t specula:latest .       (docker build works the same)
#   podman run --rm specula:latest specula info /usr/local/share/specula/scenes/cornell-mirror.json
#
# `ctest --test-dir build/release -L container` builds and runs it (tests/tools/container_test.cpp).
FROM docker.io/library/debian:12
# The packages first, from setup.sh alone, so that a change to the sources reuses this layer.
COPY tools/setup.sh /usr/src/specula/tools/setup.sh
RUN bash /usr/src/specula/tools/setup.sh image && rm -rf /var/lib/apt/lists/*
COPY . /usr/src/specula
WORKDIR /usr/src/specula
# Only the command line is built; the build tree is removed, the sources kept.
RUN cmake --preset release >/dev/null \
 && cmake --build build/release --target specula \
 && cmake --install build/release --prefix /usr/local \
 && rm -rf build
WORKDIR /
CMD ["specula", "--help"]
