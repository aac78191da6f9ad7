"""The trusted checking core: exact checkers of the witnesses in a bundle.

It imports only the error and status types, the spec loader and model, the
formula AST and types, the reference semantics and exact geometry, never an
encoder, ITMP, arena, game or solver module.
"""
