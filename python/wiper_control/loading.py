"""Loading a law file: the module, the controller class in it, and the class's
declared parameters and plants, each checked before the program is told
anything. Every refusal names the file and, where there is one, the line and
the method or entry."""

import importlib.util
import inspect
import math
import os
import sys

from wiper_control.controller import PLANTS, Controller, Parameter
from wiper_control.faults import describe_exception

REQUIRED_METHODS = ("on_tick",)
OPTIONAL_METHODS = ("reset", "on_impact")
# How each method is called (after self): a law must accept these.
CALL_ARGUMENTS = {"reset": 2, "on_impact": 1, "on_tick": 1}


class Refusal(Exception):
    """The law cannot run; the message says where and why."""


def load_module(path):
    """Compiles and runs the file as a module of its own."""
    try:
        with open(path, "rb") as file:
            source = file.read()
    except OSError as error:
        raise Refusal(f"{path}: cannot read it: {error.strerror}") from None
    try:
        code = compile(source, path, "exec")
    except SyntaxError as error:
        column = f":{error.offset}" if error.offset else ""
        raise Refusal(f"{path}:{error.lineno}{column}: {type(error).__name__}: {error.msg}"
                      " (the file does not parse)") from None
    name = "wiper_law_" + "".join(c if c.isalnum() else "_" for c in os.path.splitext(os.path.basename(path))[0])
    spec = importlib.util.spec_from_loader(name, loader=None, origin=path)
    module = importlib.util.module_from_spec(spec)
    module.__file__ = path
    sys.modules[name] = module  # dataclasses and pickling look the module up
    # A law may import helpers kept beside it (python -I leaves its folder out).
    sys.path.append(os.path.dirname(os.path.abspath(path)))
    try:
        exec(code, module.__dict__)
    except BaseException as error:  # noqa: B902 - whatever the file does while loading is a refusal
        raise Refusal(describe_exception(error, path, "loading the file")) from None
    return module


def _line(cls):
    try:
        return inspect.getsourcelines(cls)[1]
    except (OSError, TypeError):
        return "?"


def controller_classes(module):
    """The classes defined in the file (not imported) that are controllers:
    derived from Controller, or with an on_tick of their own."""
    found = []
    for value in vars(module).values():
        if not inspect.isclass(value) or value.__module__ != module.__name__:
            continue
        if (issubclass(value, Controller) and value is not Controller) or "on_tick" in vars(value):
            found.append(value)
    return found


def choose_class(module, path, class_name):
    if class_name:
        cls = vars(module).get(class_name)
        if not inspect.isclass(cls):
            classes = ", ".join(f"{c.__name__} (line {_line(c)})" for c in controller_classes(module)) or "none"
            raise Refusal(f"{path}: no class {class_name} (controller.class); controller classes in the file: {classes}")
        return cls
    classes = controller_classes(module)
    if not classes:
        raise Refusal(f"{path}: no controller class (a class derived from wiper_control.Controller, "
                      "or with an on_tick method)")
    if len(classes) > 1:
        listed = ", ".join(f"{c.__name__} (line {_line(c)})" for c in classes)
        raise Refusal(f"{path}: several controller classes: {listed}; name one with controller.class")
    return classes[0]


def check_methods(cls, path):
    where = f"{path}:{_line(cls)} in class {cls.__name__}"
    for method in REQUIRED_METHODS + OPTIONAL_METHODS:
        function = getattr(cls, method, None)
        if function is None:
            if method in REQUIRED_METHODS:
                raise Refusal(f"{where}: no method {method} (a controller needs "
                              "on_tick(self, arms) returning a wiper_control.Command)")
            continue
        if not callable(function):
            raise Refusal(f"{where}: {method} is a {type(function).__name__}, not a method")
        try:
            inspect.signature(function).bind(None, *([None] * CALL_ARGUMENTS[method]))
        except TypeError:
            line = getattr(getattr(function, "__code__", None), "co_firstlineno", "?")
            raise Refusal(f"{path}:{line} in {method}: it takes {inspect.signature(function)}, "
                          f"but is called with {CALL_ARGUMENTS[method]} argument(s) after self") from None
        except ValueError:
            pass  # no signature to check (a builtin): the call itself will tell


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def check_parameters(cls, path):
    """The declared table, entry by entry: the program trusts what it is sent."""
    where = f"{path}:{_line(cls)} in class {cls.__name__}"
    table = getattr(cls, "parameters", ())
    if not isinstance(table, (list, tuple)):
        raise Refusal(f"{where}: parameters is a {type(table).__name__}, not a list of wiper_control.Parameter")
    names = set()
    for index, p in enumerate(table):
        entry = f"{where}: parameters[{index}]"
        if not isinstance(p, Parameter):
            raise Refusal(f"{entry} is a {type(p).__name__}, not a wiper_control.Parameter")
        entry += f" ({p.name!r})"
        if not isinstance(p.name, str) or not p.name.isidentifier() or p.name.startswith("_"):
            raise Refusal(f"{entry}: the name must be a Python identifier not starting with _")
        if p.name in names:
            raise Refusal(f"{entry}: declared twice")
        if hasattr(cls, p.name):
            raise Refusal(f"{entry}: the class already has an attribute {p.name} (the value becomes self.{p.name})")
        names.add(p.name)
        if not (_number(p.min) and _number(p.max)) or math.isnan(p.min) or math.isnan(p.max) or not p.min <= p.max:
            raise Refusal(f"{entry}: the range [{p.min!r}, {p.max!r}] is not two numbers, min <= max")
        if p.default is not None and not (_number(p.default) and p.min <= p.default <= p.max):
            raise Refusal(f"{entry}: the default {p.default!r} is not a number in [{p.min!r}, {p.max!r}]")
        for field in ("unit", "meaning"):
            if not isinstance(getattr(p, field), str):
                raise Refusal(f"{entry}: {field} is not a string")
    return list(table)


def plants_mask(cls, path):
    plants = getattr(cls, "plants", ())
    if isinstance(plants, str):
        plants = (plants,)
    mask = 0
    for plant in plants:
        if plant not in PLANTS:
            raise Refusal(f"{path}:{_line(cls)} in class {cls.__name__}: plants names {plant!r}, "
                          f"not one of {', '.join(PLANTS)}")
        mask |= 1 << PLANTS.index(plant)
    return mask


class LoadedLaw:
    """The class chosen in the file, with what DESCRIBE tells the program."""

    def __init__(self, path, class_name=None):
        self.path = path
        module = load_module(path)
        self.cls = choose_class(module, path, class_name)
        check_methods(self.cls, path)
        self.parameters = check_parameters(self.cls, path)
        self.plants = plants_mask(self.cls, path)
        name = getattr(self.cls, "name", None)
        self.name = name if isinstance(name, str) and name else self.cls.__name__

    def create(self, texts):
        """An instance, its parameters set as attributes before __init__ runs.
        `texts` are the program's (every declared parameter, validated)."""
        declared = {p.name for p in self.parameters}
        values = {}
        for name, text in texts:
            if name not in declared:
                raise Refusal(f"{self.path}: parameter {name} is not declared by {self.cls.__name__}")
            try:
                values[name] = float(text)
            except ValueError:
                raise Refusal(f"{self.path}: parameter {name}: {text!r} is not a number") from None
        for p in self.parameters:  # the program sends them all; NaN is "not given"
            values.setdefault(p.name, math.nan if p.default is None else float(p.default))
        instance = self.cls.__new__(self.cls)
        for name, value in values.items():
            setattr(instance, name, value)
        instance.parameters = dict(values)
        try:
            instance.__init__()
        except BaseException as error:  # noqa: B902 - any failure to create is a refusal
            raise Refusal(describe_exception(error, self.path, "__init__")) from None
        return instance
