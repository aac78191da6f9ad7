"""The Lark grammar of the spec language (data: ``rimmp.lark``), loaded by :mod:`rimmp_fm.lang.parser`."""
