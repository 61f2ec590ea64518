"""granutools: Python tools of the granuFoam CFD-DEM-PBM project.

Each tool is a module with a ``main(argv=None)`` function, started from the
shell by its wrapper in ``tools/bin`` (on PATH after ``. etc/bashrc``).
"""
