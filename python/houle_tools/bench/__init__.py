"""The benchmarks against other codes and across processes (docs/performance.md)."""
