#!/usr/bin/python3
"""Writes the C++ example of README.md (the first ```cpp block after '## Using cirrt from C++') as a
compilable program, so that the consumer test keeps the README honest. Usage: extract_readme_example.py
README.md OUTPUT.cpp"""
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    text = open(argv[1]).read()
    start = text.index("```cpp", text.index("## Using cirrt from C++")) + len("```cpp")
    code = text[start:text.index("```", start)].strip("\n").splitlines()
    head = [line for line in code if line.startswith(("#include", "using "))]
    body = [line for line in code if not line.startswith(("#include", "using "))]
    with open(argv[2], "w") as out:
        out.write("// Generated from README.md by extract_readme_example.py.\n")
        out.write("\n".join(["#include <memory>"] + head) + "\n\nint main()\n{\n")
        out.write("\n".join("    " + line if line else line for line in body))
        out.write("\n    return 0;\n}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
