"""One ``APIRouter`` per capability; :data:`olley.api.main.ROUTERS` mounts them under /api/v1.

A route is HTTP only: its path, request and response models from ``olley_shared.schemas``, the
/docs examples, its status codes and answer format, and one call of a service
(:mod:`olley.api.services`), whose answer it returns with ``json_response(...)`` or
``curve_response(..., media)``. CPU-bound routes are plain ``def`` (they run in the thread pool).
docs/ARCHITECTURE.md says which files to touch to add an endpoint.
"""
