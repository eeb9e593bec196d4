"""Asking "Did you mean the bottle of wine?" about a word the KB does not have, once for
commands and questions alike.

The grounder proposes the KB's nearest name (``Grounder.suggest``: by letters or by
sound); nothing is corrected without the user's yes. The question (type ``did_you_mean``)
is asked, its answer read by the answer grammar's yes / no reading; an answer that is
neither asks once more, saying yes or no. Every question and answer goes into the
record, as every other question of the dialog does.
"""

from __future__ import annotations

import dataclasses

from homekb.api.questions import User, did_you_mean
from homekb.api.steps import Exchange, Record
from homekb.lang.answers import AnswerSyntaxError, parse_answer

__all__ = ["confirm_word"]


def confirm_word(user: User, record: Record, said: str, suggestion: str) -> bool:
    """Whether the user, asked "Did you mean the <suggestion>?", says yes (or names the
    suggestion: "the bottle of wine"); False for no, for no answer, and for two answers
    that are neither."""
    question = did_you_mean.ask(said, suggestion)
    for _ in range(2):
        text = user.answer(question)
        record.transcript.append(Exchange(question.label, question.text, text))
        record.add("ask", f'Ask "{question.text}" Answer: "{text}"' if text is not None
                   else f'Ask "{question.text}" (no answer)')
        if text is None:
            return False
        try:
            answer = parse_answer(text, expects="yes_no")
        except AnswerSyntaxError:
            answer = None
        if answer is not None and answer.kind in ("yes", "no"):
            return answer.kind == "yes"
        if answer is not None and answer.phrase is not None and answer.phrase.text == suggestion:
            return True  # "yes, the bottle of wine" / "the bottle of wine"
        question = dataclasses.replace(question, text=f'Please say yes or no: did you mean the {suggestion}, '
                                       f'not the "{said}"?')
    return False
