# Olley: REST API (port 8000) and 3D dashboard (port 8080) in one image.
# Build from the repository root:  docker build -f docker/Dockerfile -t olley .
# Run:                             docker run --rm -p 8000:8000 -p 8080:8080 olley
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    NUMBA_CACHE_DIR=/app/numba-cache

WORKDIR /app

# The locked dependencies first (exact versions, sha256 hashes checked, the build backend
# included; no test extras), in a layer of their own that a code change does not rebuild.
COPY requirements.lock ./
RUN pip install --no-cache-dir --require-hashes -r requirements.lock

# Then the package itself (API, physics core, shared schemas, dashboard), built with the locked
# setuptools and nothing fetched beside it.
COPY pyproject.toml README.md ./
COPY backend ./backend
COPY shared ./shared
COPY frontend ./frontend
# The nonlinear engine is compiled at build time (numba, some 30 s), into a cache the server
# reads, so that no request waits for the compiler.
RUN pip install --no-cache-dir --no-deps --no-build-isolation . \
    && groupadd --gid 10001 olley \
    && useradd --create-home --uid 10001 --gid 10001 --shell /usr/sbin/nologin olley \
    && python -c "from olley.physics.nonlinear.quarter_car import compile_engine; compile_engine()" \
    && chown -R 10001:10001 /app/numba-cache

# Non-root (numeric, so the runtime can check it is not root).
USER 10001:10001

EXPOSE 8000 8080

HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/api/v1/health', timeout=4).status == 200 else 1)"]

CMD ["olley", "serve", "--host", "0.0.0.0"]
