# Curio's server (and the `curio` command line) in a container. From the
# repository root:
#
#   docker build -f docker/Dockerfile -t curio .          # or: podman build --format docker ...
#   docker build -f docker/Dockerfile --build-arg CURIO_DEMO=1 -t curio .   # with the demo maps
#   docker run -d -p 127.0.0.1:8080:8080 -v curio-data:/var/lib/curio --name curio curio
#
# The server listens on every interface of the container (a published port
# must reach it), so it always runs with an access token and a Host check: see
# docker/entrypoint.sh and README "Run it in a container". Built and
# smoke-tested by docker/test-image.sh (docs/container.md).

# The base: Docker Hub's debian:12, or the same made locally by
# docker/make-base-image.sh where no registry can be reached.
ARG BASE=debian:12

# --- build: the README's own install script, then a Release build ----------
FROM ${BASE} AS build
# The tree lives at /opt/curio in every stage: the server finds its web client,
# dictionaries and API contract under the folder it was built in.
WORKDIR /opt/curio
COPY scripts/install-deps.sh scripts/
RUN scripts/install-deps.sh
# Only what the image's build reads (a change to docs or tests rebuilds nothing);
# the tests and benchmarks are CI's job.
COPY CMakeLists.txt ./
COPY core core
COPY json json
COPY tools tools
COPY server server
COPY api api
COPY web web
COPY data data
COPY scripts/build.sh scripts/
RUN scripts/build.sh -DCURIO_BUILD_TESTS=OFF -DCURIO_BUILD_BENCH=OFF

# --- demo: the demo imagery, fetched from Debian packages when asked for ----
FROM ${BASE} AS demo
ARG CURIO_DEMO=0
WORKDIR /opt/curio
COPY scripts/fetch-data.sh scripts/
RUN if [ "$CURIO_DEMO" = 1 ]; then apt-get update -qq && scripts/fetch-data.sh; else mkdir -p var/data; fi

# --- runtime: the binaries and the shared libraries they load, nothing else -
FROM ${BASE} AS runtime
ARG CURIO_DEMO=0
# What `readelf -d` names as NEEDED by curio-server and curio, found with
# `dpkg -S` (libstdc++6, libgcc-s1 and libc6 are already in the base), plus
# curl for the health check. docker/test-image.sh fails if ldd misses one.
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libopencv-features2d406 \
      libsqlite3-0 libarchive13 curl \
 && rm -rf /var/lib/apt/lists/*
RUN useradd --system --user-group --uid 10001 --home-dir /var/lib/curio --no-create-home \
      --shell /usr/sbin/nologin curio \
 && install -d -o curio -g curio -m 0750 /var/lib/curio
COPY --from=build /opt/curio/build/server/curio-server /opt/curio/build/tools/curio/curio /opt/curio/bin/
COPY --from=build /opt/curio/web /opt/curio/web
COPY --from=build /opt/curio/data/vocab /opt/curio/data/vocab
COPY --from=build /opt/curio/api/openapi.yaml /opt/curio/api/openapi.yaml
COPY --from=demo /opt/curio/var/data /opt/curio/var/data
COPY docker/entrypoint.sh /opt/curio/bin/curio-container
ENV PATH=/opt/curio/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    CURIO_DEMO=${CURIO_DEMO} \
    CURIO_PORT=8080
USER curio
WORKDIR /var/lib/curio
VOLUME /var/lib/curio
EXPOSE 8080
# Reads need no token; the server answers to 127.0.0.1 whatever --allow-host says.
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s --retries=3 \
  CMD curl -fsS -o /dev/null "http://127.0.0.1:${CURIO_PORT}/api/health" || exit 1
ENTRYPOINT ["/opt/curio/bin/curio-container"]
