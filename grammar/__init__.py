"""The Lark grammar of the spec language, shipped as the data package rimmp_fm.grammar."""
