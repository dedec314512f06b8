# Curio with its data in a named volume, reachable from this machine only.
# From the repository root:
#   docker compose -f docker/compose.yaml up -d --build     (or podman-compose)
#   docker compose -f docker/compose.yaml logs curio        # the URL with the access token
# The token: $CURIO_TOKEN if set when compose runs, else one made on the first
# start and kept in the volume. To serve other machines, publish the port on
# their interface (e.g. "8080:8080") and name the host they use in
# CURIO_ALLOW_HOSTS (README "Run it in a container").
services:
  curio:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      args:
        CURIO_DEMO: "1"
    image: curio:latest
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - curio-data:/var/lib/curio
    environment:
      CURIO_TOKEN: ${CURIO_TOKEN:-}
      CURIO_ALLOW_HOSTS: ${CURIO_ALLOW_HOSTS:-}
    restart: unless-stopped
volumes:
  curio-data:
