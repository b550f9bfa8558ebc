suspensions: [eccentric]
scenario: leyni
execution:
  workers: 0
  timeout_s: -1
  executr: dask
