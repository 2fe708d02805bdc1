"""The disk cache of generated right-hand sides: keyed on the kernels' sources, pruned."""

from pathlib import Path

from wearlife.wec import kernel_cache
from wearlife.wec.hydraulic_pto import hydraulic_pto_kernel

HYDRAULIC = ("wearlife.wec.solver", "wearlife.wec.body", "wearlife.wec.hydraulic_pto")


def test_kernel_sources_follow_the_kernels_imports_only():
    files = {p.relative_to(p.parents[1]).as_posix() for p in kernel_cache.kernel_sources(HYDRAULIC)}
    # what the hydraulic PTO kernel compiles in: its chamber, valve, accumulator, seal friction
    for needed in (
        "wec/hydraulic_pto.py",
        "hydraulics/chamber.py",
        "hydraulics/check_valve.py",
        "hydraulics/accumulator.py",
        "tribology/seal_friction.py",
        "wec/solver.py",
        "wec/body.py",
    ):
        assert needed in files
    # editing the command line, a schema, a figure or a runner does not recompile kernels
    for folder in ("cli/", "config/", "plots/", "report/", "cases/", "sweep/"):
        assert not any(f.startswith(folder) for f in files), folder


def test_an_edited_source_recompiles_and_prunes_the_outdated_module(tmp_path, monkeypatch):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    dependency = tmp_path / "edited_kernel_source.py"
    dependency.write_text("X = 1\n")
    real = kernel_cache.kernel_sources
    monkeypatch.setattr(
        kernel_cache, "kernel_sources", lambda modules: (*real(modules), dependency)
    )
    folder = kernel_cache.kernel_dir()

    first = kernel_cache.generated_rhs(1, 0, ())
    assert first is not None
    cache = first._cache._cache_path  # where numba keeps this folder's compiled modules
    (module,) = folder.glob("wec_rhs_*.py")
    again = kernel_cache.generated_rhs(1, 0, ())
    assert again is not None
    assert list(folder.glob("wec_rhs_*.py")) == [module]  # same sources: the same module

    dependency.write_text("X = 2\n")
    assert kernel_cache.generated_rhs(1, 0, ()) is not None
    (edited,) = folder.glob("wec_rhs_*.py")
    assert edited != module  # new sources: a new module, the outdated one removed
    assert edited.name.split("_")[2] == module.name.split("_")[2]  # of the same topology
    assert list(Path(cache).glob(f"{edited.stem}.*"))
    assert not list(Path(cache).glob(f"{module.stem}.*"))


def test_a_kernel_not_importable_by_name_gets_no_generated_module(tmp_path, monkeypatch):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    from numba import njit

    clone = njit(hydraulic_pto_kernel.py_func)  # not the module's attribute of that name
    assert kernel_cache.generated_rhs(1, 0, ((clone, 3, 0, 0),)) is None
    assert not list(tmp_path.rglob("*.py"))
