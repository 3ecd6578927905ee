"""The package's cffi declarations against the INSTALLED headers: every
declared function with the same return and parameter types (parameter names
may differ), every declared enumerator with the same value, every declared
type present; and the installed version header against the loaded library.
The header is parsed as text here, independently of the package."""
import re

import pytest

from mmale import _mixture_cdef, _vof_cdef

LIBRARIES = [
    ("vof/vof.h", "VOF_API", "VOF_STATUS_LIST", _vof_cdef),
    ("mixture/mixture.h", "MIXTURE_API", "MIXTURE_STATUS_LIST", _mixture_cdef),
]


def strip_comments(text: str) -> str:
    return re.sub(r"//[^\n]*", "", re.sub(r"/\*.*?\*/", " ", text, flags=re.S))


def split_parameters(text: str) -> list[str]:
    parts, depth, current = [], 0, ""
    for char in text:
        depth += char == "("
        depth -= char == ")"
        if char == "," and depth == 0:
            parts.append(current)
            current = ""
        else:
            current += char
    return parts + [current]


def parameter_type(parameter: str) -> str:
    """The type of a parameter, its name dropped: "const double a[2]" ->
    "const double [2]"."""
    tokens = re.findall(r"\w+|\*|\[\s*\d*\s*\]", parameter)
    if tokens == ["void"]:
        return "void"
    names = [i for i, t in enumerate(tokens) if re.fullmatch(r"\w+", t)]
    if len(names) > 1 and all(t.startswith("[") for t in tokens[names[-1] + 1:]):
        del tokens[names[-1]]
    return " ".join(t.replace(" ", "") for t in tokens)


def signature(declaration: str) -> tuple[str, str, tuple[str, ...]]:
    """(return type, name, parameter types) of "RET NAME(PARAMS)"."""
    match = re.fullmatch(r"\s*(.*?)\b(\w+)\s*\((.*)\)\s*;?\s*", declaration, flags=re.S)
    assert match, f"cannot parse the declaration {declaration!r}"
    result = " ".join(re.findall(r"\w+|\*", match.group(1)))
    return result, match.group(2), tuple(parameter_type(p) for p in split_parameters(match.group(3)))


def header_functions(header: str, api: str) -> dict[str, tuple]:
    text = strip_comments(header)
    functions = {}
    for body in re.findall(rf"\b{api}\s+([^;]+);", text):
        if "#define" in body:
            continue
        result, name, parameters = signature(body)
        functions[name] = (result, parameters)
    return functions


def enum_values(body: str) -> dict[str, int]:
    """The enumerators of an enum body (explicit values, or previous + 1);
    preprocessor lines and a status-list invocation are skipped."""
    body = re.sub(r"^\s*#.*$", "", body, flags=re.M)
    body = re.sub(r"\b\w+_STATUS_LIST\(\w+\)", "", body)
    values, following = {}, 0
    for entry in filter(None, (e.strip() for e in body.split(","))):
        name, _, value = (part.strip() for part in entry.partition("="))
        following = int(value, 0) if value else following
        values[name] = following
        following += 1
    return values


def header_enumerators(header: str, status_list: str) -> dict[str, int]:
    """Every enumerator of the header with its value: the status X-macro
    list and the typedef'd enums."""
    text = strip_comments(header)
    values = {name: int(value) for name, value in
              re.findall(r"X\((\w+),\s*(\d+)\s*,", text[text.index(f"#define {status_list}"):])}
    for body in re.findall(r"typedef\s+enum\s+\w+\s*\{(.*?)\}", text, flags=re.S):
        values.update(enum_values(body))
    return values


def function_pointer_types(text: str) -> dict[str, tuple]:
    """typedef RET (*NAME)(PARAMS); -> NAME: (RET, parameter types)."""
    types = {}
    for result, name, parameters in re.findall(r"typedef\s+([^;{}()]*?)\(\s*\*\s*(\w+)\s*\)\s*\(([^;]*?)\)\s*;",
                                                strip_comments(text)):
        declared = signature(f"{result} {name}({parameters});")
        types[name] = (declared[0], declared[2])
    return types


def declared_enumerators(types: str) -> dict[str, int]:
    values = {}
    for body in re.findall(r"enum\s+\w+\s*\{(.*?)\}", types, flags=re.S):
        values.update(enum_values(body))
    return values


def mismatches(header: str, api: str, status_list: str, declarations) -> list[str]:
    """Every disagreement between the declarations and the header text."""
    problems = []
    functions = header_functions(header, api)
    for declaration in declarations.FUNCTIONS:
        result, name, parameters = signature(declaration)
        if name not in functions:
            problems.append(f"{name}: not in the header")
        elif functions[name] != (result, parameters):
            problems.append(f"{name}: declared {(result, parameters)}, header {functions[name]}")
    enumerators = header_enumerators(header, status_list)
    for name, value in declared_enumerators(declarations.TYPES).items():
        if enumerators.get(name) != value:
            problems.append(f"{name}: declared {value}, header {enumerators.get(name)}")
    text = " ".join(strip_comments(header).split())
    for typedef in re.findall(r"typedef struct \w+ \w+;", " ".join(declarations.TYPES.split())):
        if typedef not in text:
            problems.append(f"'{typedef}' not in the header")
    header_pointers = function_pointer_types(header)
    for name, declared in function_pointer_types(declarations.TYPES).items():
        if header_pointers.get(name) != declared:
            problems.append(f"{name}: declared {declared}, header {header_pointers.get(name)}")
    return problems


@pytest.mark.parametrize("header_name, api, status_list, declarations", LIBRARIES)
def test_declarations_match_installed_header(installed_header, header_name, api, status_list, declarations):
    assert mismatches(installed_header(header_name), api, status_list, declarations) == []


@pytest.mark.parametrize("header_name, api, status_list, declarations", LIBRARIES)
def test_every_declaration_is_checked(installed_header, header_name, api, status_list, declarations):
    # The comparison sees every declared function: none can slip past a
    # parser that skipped it.
    functions = header_functions(installed_header(header_name), api)
    declared = {signature(d)[1] for d in declarations.FUNCTIONS}
    assert declared <= set(functions)
    assert len(declared) == len(declarations.FUNCTIONS)


def test_a_drifted_header_is_caught(installed_header):
    # The comparison itself can fail: change a parameter type, a return
    # type and an enumerator value in a copy of the header.
    header = installed_header("vof/vof.h")
    drifted = header.replace("VOF_API vof_status vof_mesh_volume_fractions_disk(const vof_mesh *mesh,",
                             "VOF_API vof_status vof_mesh_volume_fractions_disk(vof_mesh *mesh,")
    drifted = drifted.replace("VOF_API uint32_t vof_version_number(void);", "VOF_API int vof_version_number(void);")
    drifted = drifted.replace("VOF_REMAP_SECOND_ORDER = 2", "VOF_REMAP_SECOND_ORDER = 3")
    drifted = drifted.replace("X(VOF_ERROR_CFL_VIOLATION, 9,", "X(VOF_ERROR_CFL_VIOLATION, 10,")
    drifted = drifted.replace("(*vof_level_set)(double x, double y,", "(*vof_level_set)(double x, float y,")
    problems = mismatches(drifted, "VOF_API", "VOF_STATUS_LIST", _vof_cdef)
    assert [p.split(":")[0] for p in problems] == ["vof_version_number", "vof_mesh_volume_fractions_disk",
                                                   "VOF_ERROR_CFL_VIOLATION", "VOF_REMAP_SECOND_ORDER",
                                                   "vof_level_set"]


def test_parameter_names_do_not_matter():
    assert signature("vof_status f(const double a[2], int64_t n);") == \
        signature("vof_status f(const double b[2], int64_t m);")
    assert signature("vof_status f(const double a[2]);") != signature("vof_status f(const double *a);")


@pytest.mark.parametrize("header_name, prefix, module", [("vof/vof_version.h", "VOF", "mmale.vof"),
                                                         ("mixture/mixture_version.h", "MIXTURE", "mmale.mixture")])
def test_installed_version_header_is_the_loaded_library(installed_header, header_name, prefix, module):
    import importlib
    text = installed_header(header_name)
    parts = [re.search(rf"#define {prefix}_VERSION_{part} (\d+)", text).group(1)
             for part in ("MAJOR", "MINOR", "PATCH")]
    assert importlib.import_module(module).library_version == ".".join(parts)
