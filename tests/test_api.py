"""The public API: what ``p3p_classify`` exports, and that it is documented."""
import importlib
import inspect
import pkgutil

import p3p_classify

ENTRY_POINTS = ("solve", "classify", "scene", "solve_scene")


def _public_members(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n, v in vars(module).items() if not n.startswith("_")
                 and (inspect.isfunction(v) or inspect.isclass(v)) and v.__module__ == module.__name__]
    return [(n, getattr(module, n)) for n in names]


def _has_own_docstring(obj) -> bool:
    doc = inspect.getdoc(obj) or ""
    if inspect.isclass(obj) and doc.startswith(obj.__name__ + "("):       # dataclass's generated signature
        return False
    return bool(doc.strip())


def test_all_resolves_and_holds_the_api():
    for name in p3p_classify.__all__:
        assert getattr(p3p_classify, name) is not None, name
    assert set(ENTRY_POINTS) | {"SolveResult", "Classification", "Scene", "SceneResult", "Pose", "P3PError",
                                "InputError", "GeometryError", "PrecisionError", "InternalError"} <= set(p3p_classify.__all__)
    assert set(p3p_classify.__all__) <= set(dir(p3p_classify))
    assert len(dir(p3p_classify)) == len(set(dir(p3p_classify)))
    namespace = {}
    exec("from p3p_classify import *", namespace)
    assert set(p3p_classify.__all__) <= set(namespace)


def test_errors_are_one_hierarchy():
    from p3p_classify import GeometryError, InputError, InternalError, P3PError, PrecisionError
    assert all(issubclass(c, P3PError) for c in (InputError, GeometryError, PrecisionError, InternalError))
    assert issubclass(GeometryError, InputError) and issubclass(InputError, ValueError)


# A package's public function may not share its name with one of its modules: then
# `import p3p_classify.pkg.name as m` would give the function.  No exception is allowed.
KNOWN_CLASHES: dict = {}


def test_no_public_name_is_also_a_submodule():
    for pkg_name in ["p3p_classify"] + [f"p3p_classify.{m.name}" for m in pkgutil.iter_modules(p3p_classify.__path__)
                                         if m.ispkg]:
        pkg = importlib.import_module(pkg_name)
        subs = {m.name for m in pkgutil.iter_modules(getattr(pkg, "__path__", []))}
        clash = {n for n in subs & set(getattr(pkg, "__all__", ())) if not inspect.ismodule(getattr(pkg, n))}
        assert clash == KNOWN_CLASHES.get(pkg_name, set()), (pkg_name, clash)


def test_submodules_import_as_modules():
    import p3p_classify.engine.solve as m
    assert inspect.ismodule(m) and m.__name__ == "p3p_classify.engine.solve"
    import p3p_classify.engine.classify as c
    assert inspect.ismodule(c)
    import p3p_classify.geometry.scenes as s
    assert inspect.ismodule(s)


def test_every_public_name_has_a_docstring():
    missing = []
    for name, obj in _public_members(p3p_classify):
        if (inspect.isclass(obj) or inspect.isfunction(obj)) and not _has_own_docstring(obj):
            missing.append(name)
    assert not missing, missing


def test_entry_points_have_doctest_examples():
    doc = p3p_classify.__doc__
    for name in ENTRY_POINTS:
        assert ">>> from p3p_classify import" in doc and any(
            line.lstrip(">. ").startswith(("res = " + name, name + "(", "s = " + name, "pose = " + name, "classify("))
            or f"{name}(" in line for line in doc.splitlines() if line.startswith((">>>", "..."))), name


def test_version_matches_the_package_metadata():
    from importlib.metadata import PackageNotFoundError, version
    try:
        assert version("p3p_classify") == p3p_classify.__version__
    except PackageNotFoundError:
        pass
