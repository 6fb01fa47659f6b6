"""Writes a generated block into a Markdown file: the text from the line starting with `begin`
through the `end` marker's line is replaced by `block` (which holds both markers and ends with a
newline); without the markers, the block is appended. Shared by the tools/report_issue*.py
scripts that write docs/BENCHMARKS.md."""


def write_block(doc, begin, end, block):
    text = open(doc).read()
    if begin in text:
        i = text.index(begin)
        j = text.index(end, i) + len(end) + 1
        text = text[:i] + block + text[j:]
    else:
        text = text.rstrip("\n") + "\n\n" + block
    open(doc, "w").write(text)
