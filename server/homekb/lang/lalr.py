"""Building the project's Lark parsers from grammar/*.lark, the same way for each.

All three grammars (Manchester class expressions, commands, answers) are LALR with a
contextual lexer and a transformer applied while parsing; building one costs tens of
milliseconds, so each module builds its parser once and caches it. The command grammar
is composed of several files and generated parts (``homekb.lang.commands``), so it is
given as text.
"""

from __future__ import annotations

from collections.abc import Sequence

from lark import Lark, Transformer

from homekb.paths import GRAMMAR_DIR


def lalr_parser(grammar: str, transformer: Transformer, start: Sequence[str] | None = None) -> Lark:
    """The LALR parser of ``grammar/<grammar>`` that builds its result with ``transformer``."""
    return lalr_parser_of((GRAMMAR_DIR / grammar).read_text(encoding="utf-8"), transformer, start)


def lalr_parser_of(text: str, transformer: Transformer, start: Sequence[str] | None = None) -> Lark:
    """The LALR parser of the grammar ``text`` that builds its result with ``transformer``."""
    options = {"start": list(start)} if start else {}
    return Lark(
        text,
        parser="lalr",
        lexer="contextual",
        transformer=transformer,
        maybe_placeholders=True,
        propagate_positions=False,
        **options,
    )
