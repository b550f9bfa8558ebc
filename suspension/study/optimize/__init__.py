"""Design optimisation on the study runner: ``optimize:`` instead of ``design:`` in a study.

:mod:`.schema` reads the block, :mod:`.prepass` and :mod:`.constraints` judge a
trial, :mod:`.sampler` wraps Optuna's ask and tell (the only module importing
optuna), :mod:`.loop` drives batches through the executors and the store,
:mod:`.export` writes a trial as a template.
"""
