#!/usr/bin/env python3
"""The planner stays readable as the seed paper's Alg. 1-4 (CONTRIBUTING.md, "Keeping the planner readable"):
src/planners/CIRRTstar.cpp has at most 900 lines, the class CIRRTstar (include/cirrt/planners/CIRRTstar.h) at most
35 data members, and no function of src/planners/ is longer than 80 lines (from the first line of its declaration to
its closing brace). Exit 0 when all hold, 1 with one line per excess.

    check_planner_size.py REPOSITORY     check the repository
    check_planner_size.py --self-test    check that the checker finds each kind of excess in scratch text
"""
import pathlib
import re
import sys

MAX_FILE_LINES = 900
MAX_MEMBERS = 35
MAX_FUNCTION_LINES = 80


def strip(text):
    """The text with comments and string and character literals blanked (newlines kept, so lines still count)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text[i] in "\"'":
            quote, j = text[i], i + 1
            while j < n and text[j] != quote:
                j += 2 if text[j] == "\\" else 1
            out.append(quote + " " * (j - i - 1) + quote)
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of every function body at namespace scope in \\e text (C++ source)."""
    code = strip(text)
    found, stack, header_start = [], [], 0  # stack: 'namespace', 'type', 'function', 'other'
    for i, c in enumerate(code):
        if c in ";{}":
            if c == "{":
                header = code[header_start:i]
                at_top = all(kind == "namespace" for kind, _, _ in stack)
                if re.search(r"\bnamespace\b", header) and at_top:
                    kind = "namespace"
                elif at_top and re.search(r"\b(class|struct|union|enum)\b", header) and "(" not in header:
                    kind = "type"
                elif at_top and ")" in header:
                    kind = "function"
                else:
                    kind = "other"
                first = header_start + len(header) - len(header.lstrip())
                stack.append((kind, first, header))
            elif c == "}" and stack:
                kind, first, header = stack.pop()
                if kind == "function":
                    name = re.findall(r"([~\w:]+)\s*\(", header)
                    found.append((name[0] if name else "?", code.count("\n", 0, first) + 1,
                                  code.count("\n", 0, i) + 1))
            header_start = i + 1
    return found


def data_members(text, cls):
    """The data members declared in the body of class \\e cls in \\e text (C++ header)."""
    code = strip(text)
    m = re.search(r"\bclass\s+" + cls + r"\b[^;{]*\{", code)
    if m is None:
        return None
    depth, i, statement, members = 1, m.end(), [], []
    while depth > 0 and i < len(code):
        c = code[i]
        if c == "{":
            depth += 1
            statement.append("{}" if depth == 2 else "")
        elif c == "}":
            depth -= 1
            before = "".join(statement).rstrip()[:-2].rstrip()  # (without the block's "{}")
            if depth == 1 and re.search(r"\)(\s*(const|override|noexcept|final))*$", before):
                statement = []  # a member function defined in the class: no ';' follows
        elif depth == 1:
            if c == ";":
                s = re.sub(r"\b(public|protected|private)\s*:", "", "".join(statement)).strip()
                statement = []
                other = not s or re.match(r"(using|friend|typedef|enum|class|struct|template|static_assert)\b", s)
                if not other and "(" not in re.sub(r"\{\}", "", s):  # (not a member function)
                    # declarators: commas outside <...>
                    level, count = 0, 1
                    for ch in s:
                        level += ch == "<"
                        level -= ch == ">"
                        count += ch == "," and level == 0
                    members.extend([s] * count)
            else:
                statement.append(c)
        i += 1
    return members


def violations(root):
    found = []
    planners = root / "src" / "planners"
    main = planners / "CIRRTstar.cpp"
    lines = main.read_text(encoding="utf-8").count("\n")
    if lines > MAX_FILE_LINES:
        found.append(f"{main}: {lines} lines, more than {MAX_FILE_LINES}")
    header = root / "include" / "cirrt" / "planners" / "CIRRTstar.h"
    members = data_members(header.read_text(encoding="utf-8"), "CIRRTstar")
    if members is None:
        found.append(f"{header}: no class CIRRTstar")
    elif len(members) > MAX_MEMBERS:
        found.append(f"{header}: class CIRRTstar has {len(members)} data members, more than {MAX_MEMBERS}")
    for path in sorted(planners.glob("*.cpp")):
        for name, first, last in functions(path.read_text(encoding="utf-8")):
            if last - first + 1 > MAX_FUNCTION_LINES:
                found.append(f"{path}:{first}: {name} has {last - first + 1} lines, more than {MAX_FUNCTION_LINES}")
    return found, lines, 0 if members is None else len(members)


def self_test():
    body = "\n".join("    x += %d;  // a \"quoted { brace\" in a comment" % k for k in range(80))
    source = ("// { a brace in a comment\nnamespace\n{\n    constexpr int table[] = {1, 2};\n}\n"
              "int cirrt::X::f(int a)\n{\n    int x = 0;\n" + body + "\n    return x;\n}\n"
              "int cirrt::X::g()\n{\n    const char *s = \"}\";\n    return 1;\n}\n")
    got = {name: last - first + 1 for name, first, last in functions(source)}
    ok = got == {"cirrt::X::f": 85, "cirrt::X::g": 5}
    members = ("class CIRRTstar : public Base\n{\npublic:\n    void f(int a) const { g(); }\n    int get() const\n"
               "    {\n        return a_;\n    }\n    struct Node\n    {\n        int inner;\n    };\n"
               "protected:\n    using T = int;\n    friend class Team;\n    int a_{0}, b_;\n"
               "    std::map<int, double> c_;\n    std::pair<int, int> d_{f(1), 2};\n    void h();\n};\n")
    found = data_members(members, "CIRRTstar")
    ok = ok and found is not None and len(found) == 4
    if not ok:
        print(f"self-test failed: functions {got}, members {found}")
        return 1
    print("self-test passed: an 85-line function and 4 data members found")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    found, lines, members = violations(pathlib.Path(argv[1]))
    for v in found:
        print(v)
    if not found:
        print(f"CIRRTstar.cpp {lines} lines (at most {MAX_FILE_LINES}), CIRRTstar {members} data members (at most "
              f"{MAX_MEMBERS}), no function of src/planners/ over {MAX_FUNCTION_LINES} lines")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
