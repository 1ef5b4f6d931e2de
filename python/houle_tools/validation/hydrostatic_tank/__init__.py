"""The tables of the still-tank experiments of validation/hydrostatic-tank/run.sh
(docs/validation/hydrostatic-tank.md)."""
