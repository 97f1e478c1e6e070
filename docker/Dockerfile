# The workspace on Debian bookworm, built by the same script CI and the README use.
#   docker build -f docker/Dockerfile -t scd .
#   docker run --rm scd make test        # or: make demo
FROM debian:bookworm

WORKDIR /ws
COPY scripts/install_deps.sh /ws/scripts/install_deps.sh
RUN apt-get update -q && apt-get install -y -q --no-install-recommends make sudo \
    && /ws/scripts/install_deps.sh

COPY . /ws
RUN make build

CMD ["make", "demo"]
