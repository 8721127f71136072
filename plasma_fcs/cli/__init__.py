"""The command line: argparse, and the translation of the library's errors into flags.

Owns the parser and commands (`main`), the shared flags (`common`), the error wording
(`errors`) and the commands of each part (`studies` and its printed account `study_text`,
`envelope`, `free_flight`, `gusts`).

May import: everything. Nothing imports it but ``plasma_fcs.__main__``.
"""
