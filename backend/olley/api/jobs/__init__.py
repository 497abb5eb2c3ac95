"""Background sweeps: the store on disk, the runner's threads, the engine (local or Dask)."""
