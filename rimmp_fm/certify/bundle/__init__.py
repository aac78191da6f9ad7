"""Writing a certificate bundle: the pipeline run, every file, the manifest.

:mod:`.build` runs the pipeline on a spec and writes the bundle; :mod:`.bundle`
is its layout and manifest, :mod:`.serialize` the file formats, :mod:`.readme`
the README, :mod:`.unsatcerts` the unsat certificates and :mod:`.kyx` the
KeYmaera X archive (``rimmp-check SPEC --kyx FILE``).
"""
