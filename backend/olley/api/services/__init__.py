"""The services: each turns a request model into core objects once, computes, and builds the
answer model. One module per capability; routes call them, and so does the report."""
