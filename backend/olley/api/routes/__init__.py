"""One ``APIRouter`` per capability; :data:`olley.api.main.ROUTERS` mounts them under /api/v1.

To add a capability, copy ``quarter_car.py``: request and response schemas from
``olley_shared.schemas``, a plain ``def`` route per endpoint (CPU-bound work runs in the thread
pool), ``response_model=`` for ``/docs``, ``responses=CURVE_RESPONSES`` (curves) or
``ERROR_RESPONSES``, ``Body(openapi_examples=...)``, and three lines in the body: convert the
request (:mod:`olley.api.services.convert`), make one core call, return ``curve_response(...)`` or
``json_response(...)``. Then add the router to ``ROUTERS``.
"""
