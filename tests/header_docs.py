"""A scan of the public C++ headers: every public class, struct, enum and function declaration
has a Doxygen ``///`` comment right above it (or a trailing ``///<``). A heuristic line
scanner (no C++ parser): it tracks braces and access sections, skips function bodies, and
treats a line that opens a declaration as one declaration."""

import re, pathlib
DECL_TYPE = re.compile(r'^(\s*)(?:template\s*<.*>\s*)?(class|struct|enum class|enum)\s+(\w+)\b(?!.*;\s*$)')
FUNC = re.compile(r'^(\s*)(?:template\s*<[^>]*>\s*)?(?:(?:static|inline|constexpr|virtual|explicit|friend|\[\[nodiscard\]\])\s+)*'
                  r'(?:[\w:<>,\s\*&]+?[\s\*&])?(~?\w+|operator\S+)\s*\((?!\s*\*)')
SKIP_WORDS = {"if", "for", "while", "switch", "return", "sizeof", "static_assert", "using", "throw", "delete", "new", "case", "catch", "else", "do"}
def scan(path):
    """(line number, name) of public declarations without a /// comment before (or ///< after)."""
    lines = path.read_text().splitlines()
    out = []
    stack = []  # (kind, indent, public)
    depth_paren = 0
    in_body = 0  # inside a function body (brace depth)
    braces = []  # kinds of open braces: 'ns', 'class', 'struct', 'body', 'enum', 'other'
    access_public = []
    pending_cont = False
    for i, raw in enumerate(lines):
        line = raw.split("//")[0] if not raw.strip().startswith("///") else ""
        s = raw.strip()
        in_function = "body" in braces or "enum" in braces
        cls_public = access_public[-1] if access_public else True
        if not in_function and not pending_cont and s and not s.startswith(("//", "#", "}", "public", "private", "protected", ":", ",")):
            m = DECL_TYPE.match(line)
            f = FUNC.match(line) if not m else None
            name = (m.group(3) if m else (f.group(2) if f else None))
            if name and name not in SKIP_WORDS and cls_public and not s.startswith(("return", "using", "namespace", "friend")):
                if f and ("=" in line.split("(")[0]):
                    name = None  # an initialised variable
            if name and name not in SKIP_WORDS and cls_public:
                prev = i - 1
                while prev >= 0 and (lines[prev].strip().startswith("template") or lines[prev].strip() == ""):
                    if lines[prev].strip() == "": break
                    prev -= 1
                documented = (prev >= 0 and lines[prev].strip().startswith("///")) or "///<" in raw
                if not documented:
                    out.append((i + 1, name))
        # track structure
        ss = re.sub(r'"([^"\\]|\\.)*"', '""', line)
        pending_cont = ss.count("(") > ss.count(")") or (pending_cont and ss.count(")") <= ss.count("("))
        for ch in ss:
            if ch == "{":
                if "body" in braces or "enum" in braces:
                    braces.append("body")
                elif re.search(r'\bnamespace\b', ss):
                    braces.append("ns")
                elif re.search(r'\benum\b', ss):
                    braces.append("enum")
                elif re.search(r'\b(class|struct|union)\b', ss) and not re.search(r'\)\s*(const)?\s*(noexcept)?\s*\{', ss):
                    braces.append("class" if re.search(r'\bclass\b', ss) else "struct")
                    access_public.append(not re.search(r'\bclass\b', ss))
                else:
                    braces.append("body")
            elif ch == "}":
                if braces:
                    k = braces.pop()
                    if k in ("class", "struct") and access_public:
                        access_public.pop()
        if "body" not in braces and access_public:
            if re.match(r'^\s*public\s*:', raw): access_public[-1] = True
            elif re.match(r'^\s*(private|protected)\s*:', raw): access_public[-1] = False
    return out

