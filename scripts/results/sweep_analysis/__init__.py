"""Sweep analysis: the batch sweeps' run records (out/sweeps/*.jsonl, docs/SWEEPS.md) turned into
docs/RESULTS.md and its figures.

  records  reads the JSONL files into a pandas DataFrame, one row per run
  stats    the statistics (type-7 quantiles with "never" = +inf, rates, times to a level,
           coverage at a time, curves)
  claims   the paper's claims and their verdict rules, read from config/results/claims.yaml
  figures  the line charts (matplotlib)
  report   the report's sections, rendered by templates/RESULTS.md.j2 (jinja2)

The entry point is scripts/results/make_results.py.
"""
