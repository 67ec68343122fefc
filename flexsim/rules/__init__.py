"""The rule base: which vehicle states allow which parameter changes, and the validator applying it.

Rooms: :mod:`~flexsim.rules.model` (rules and matching), :mod:`~flexsim.rules.conditions` (the
condition compiler), :mod:`~flexsim.rules.load` (the rule files), :mod:`~flexsim.rules.render`
(tree, table), :mod:`~flexsim.rules.validator` (every step's check). ``flexsim.rules.base``
re-exports the first four for code written against the former single module.
"""
