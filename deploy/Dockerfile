# hotbed-server image from Debian 12 packages only. Build from the repository root:
#   docker build -f deploy/Dockerfile -t hotbed-server .
# Run with a volume for the data directory and a tokens file (required off loopback):
#   docker run -p 50051:50051 -v hotbed-data:/data -v $PWD/tokens:/etc/hotbed/tokens:ro hotbed-server
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN deploy/setup.sh \
 && cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DHOTBED_BUILD_TESTS=OFF -DHOTBED_BUILD_BENCH=OFF \
 && cmake --build /build -j"$(nproc)" --target hotbed hotbed-server hotbed-worker \
 && cmake --install /build --prefix /opt/hotbed

FROM debian:12
# The shared libraries the binaries link, from the same Debian packages as the build.
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libgrpc29 libprotobuf32 libhdf5-103-1 libhdf5-cpp-103-1 libspdlog1.10 libfmt9 \
      libsqlite3-0 libgomp1 ca-certificates \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --home /data hotbed && mkdir -p /data && chown hotbed /data
COPY --from=build /opt/hotbed /usr/local
USER hotbed
VOLUME /data
EXPOSE 50051
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/hotbed-server", "--listen", "0.0.0.0:50051", "--data", "/data", \
            "--tokens", "/etc/hotbed/tokens"]
