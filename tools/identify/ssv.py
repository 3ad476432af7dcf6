"""SSP 1.0 parameter sets (`.ssv`, SystemStructureParameterValues) of FMU parameters.

An `.ssv` file holds one `ssv:ParameterSet` of `ssv:Parameter name=... <ssv:Real value=.../>`,
the names being the robot FMU's parameter names (`link[1].mass`, `drive[3].viscous`, ...):
an SSP can reference it from a component's ParameterBinding (`source="identified.ssv"`), and
`read_ssv` gives the {name: value} to set as start values in any FMPy master.

A value may carry a `unit` (SSP 1.0, 5.3.1), defined in the set's `ssv:Units` by its
`ssc:BaseUnit`: it is converted to SI base units (`factor * value + offset`), the units of
every FMU parameter here, and `read_parameter_set` returns each such value's base-unit
exponents so that a caller holding the FMU's modelDescription can check the dimension
(`ssp/generate.py` does). A unit the set does not define is refused, naming it.
"""
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape, quoteattr

SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
# The exponents of an ssc:BaseUnit (and of an FMI 2.0 BaseUnit), in this order.
BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


# Characters of a String value written as character references: an XML parser turns a line
# break or tab written as such in an attribute value into a space (XML 1.0, 3.3.3), a
# reference it keeps.
ATTRIBUTE_REFERENCES = {"\n": "&#10;", "\r": "&#13;", "\t": "&#9;"}


def ssv_text(values, name, description=""):
    """The text of the parameter set `name` of `values` ({parameter: value}; a Python int is an
    ssv:Integer, a str an ssv:String (line breaks and tabs kept, as ATTRIBUTE_REFERENCES), any
    other number an ssv:Real written exactly), `description` as a comment."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>']
    if description:
        lines.append(f"<!-- {escape(description).replace('--', '- -')} -->")
    lines += [f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" version="1.0" name={quoteattr(name)}>', "  <ssv:Parameters>"]
    for n, v in values.items():
        if isinstance(v, str):
            kind, text = "String", quoteattr(v, ATTRIBUTE_REFERENCES)
        else:
            kind, text = ("Integer", str(v)) if isinstance(v, int) else ("Real", repr(float(v)))
            text = f'"{text}"'
        lines.append(f'    <ssv:Parameter name={quoteattr(n)}><ssv:{kind} value={text}/></ssv:Parameter>')
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>", ""]
    return "\n".join(lines)


def write_ssv(path, values, name, description=""):
    """Writes the Real parameter set `name` of `values` to `path` (every value as a Real)."""
    with open(path, "w", encoding="utf-8") as f:
        f.write(ssv_text({n: float(v) for n, v in values.items()}, name, description))


def _units(root, path):
    """{unit name: (factor, offset, exponents)} of the set's ssv:Units."""
    units = {}
    for unit in root.iterfind(f"{{{SSV_NS}}}Units/{{{SSC_NS}}}Unit"):
        base = unit.find(f"{{{SSC_NS}}}BaseUnit")
        name = unit.get("name")
        if base is None:
            raise ValueError(f"{path}: unit {name!r} has no ssc:BaseUnit")
        try:
            exponents = tuple(int(base.get(b, "0")) for b in BASE_UNITS)
            units[name] = (float(base.get("factor", "1")), float(base.get("offset", "0")), exponents)
        except ValueError as e:
            raise ValueError(f"{path}: unit {name!r}: {e}") from None
    return units


def read_parameter_set(path, integers=False):
    """(set name, {name: value}, {name: base-unit exponents}) of the parameter set in `path`.

    Reals given with a `unit` are converted to SI base units and have their exponents (in the
    order of BASE_UNITS) in the third dict; Reals without one are taken as given (the FMU's
    unit). Integers are read too when `integers` is true. Raises ValueError naming the file and
    the parameter for anything else."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ValueError(f"cannot read the parameter set {path}: {e}") from None
    if root.tag != f"{{{SSV_NS}}}ParameterSet":
        raise ValueError(f"{path} is not an SSP 1.0 ParameterSet (root element {root.tag})")
    units = _units(root, path)
    values, dimensions = {}, {}
    for p in root.iterfind(f"{{{SSV_NS}}}Parameters/{{{SSV_NS}}}Parameter"):
        name = p.get("name")
        real, integer = p.find(f"{{{SSV_NS}}}Real"), p.find(f"{{{SSV_NS}}}Integer")
        if integer is not None and integers:
            values[name] = _number(int, integer, path, name)
            continue
        if real is None:
            kinds = "neither Real nor Integer" if integers else "not a Real (only Real parameters are read)"
            raise ValueError(f"{path}: parameter {name} is {kinds}; FMPy cannot set Booleans from a parameter "
                             "set (docs/masters.md)")
        value = _number(float, real, path, name)
        unit = real.get("unit")
        if unit is not None:
            if unit not in units:
                defined = ", ".join(units) or "none"
                raise ValueError(f"{path}: parameter {name} is given in unit {unit!r}, which the set's ssv:Units "
                                 f"do not define (defined: {defined}); define it with its ssc:BaseUnit, or give "
                                 "the value in the FMU's SI unit without a unit attribute")
            factor, offset, exponents = units[unit]
            value = factor * value + offset
            dimensions[name] = exponents
        values[name] = value
    return root.get("name"), values, dimensions


def _number(kind, element, path, name):
    text = element.get("value")
    try:
        return kind(text)
    except (TypeError, ValueError):
        what = "an integer" if kind is int else "a number"
        raise ValueError(f"{path}: parameter {name} has value {text!r}, not {what}") from None


def read_ssv(path):
    """{name: value} of the Real parameters of the parameter set in `path`, in SI units."""
    _, out, _ = read_parameter_set(path)
    if not out:
        raise ValueError(f"{path}: no ssv:Parameter in it (namespace {SSV_NS})")
    return out


def base_unit_exponents(model_description, variable):
    """The base-unit exponents and (factor, offset) of `variable`'s unit in an FMPy model
    description; exponents all zero and (1, 0) for a variable without a unit."""
    unit = variable.unit or (variable.declaredType.unit if variable.declaredType is not None else None)
    if unit is None:
        return (0,) * len(BASE_UNITS), (1.0, 0.0)
    for u in model_description.unitDefinitions:
        if u.name == unit:
            b = u.baseUnit
            if b is None:
                return (0,) * len(BASE_UNITS), (1.0, 0.0)
            return tuple(int(getattr(b, n) or 0) for n in BASE_UNITS), (float(b.factor), float(b.offset))
    raise ValueError(f"the FMU declares unit {unit!r} of {variable.name} but does not define it")


def check_dimensions(model_description, dimensions, path):
    """Raises ValueError, naming the parameter and both units, for a value of the set in `path`
    given in a unit (`dimensions`, the third result of read_parameter_set) of another dimension
    than the FMU variable's, or for an FMU unit that is not SI (the value was converted to SI)."""
    variables = {v.name: v for v in model_description.modelVariables}
    for name, exponents in dimensions.items():
        if name not in variables:
            continue  # the caller reports unknown names
        theirs, scale = base_unit_exponents(model_description, variables[name])
        if exponents != theirs or scale != (1.0, 0.0):
            given = " ".join(f"{b}^{e}" for b, e in zip(BASE_UNITS, exponents) if e) or "dimensionless"
            wanted = " ".join(f"{b}^{e}" for b, e in zip(BASE_UNITS, theirs) if e) or "dimensionless"
            raise ValueError(f"{path}: {name} is given in a unit of {given}, but the FMU's {name} is in "
                             f"{variables[name].unit} ({wanted}); give it in a unit of that dimension")
