"""Calling a Prolog predicate with text and integers in and out, through SWI-Prolog's C interface.

Every API call crosses into Prolog as JSON text and comes back as JSON text, so the
crossing needs nothing of pyswip's term objects: building a ``Query`` of ``Functor``s and
reading ``Variable`` values back cost about 0.3 ms a call, several times what the
reasoner spends on a simple question (bench/bench_door.py measures both). Here a call is
one foreign frame, its argument term references filled with UTF-8 strings or integers,
``PL_call_predicate``, and the outputs read back as UTF-8 text.

Only the thread that owns the Prolog engine may use a door (kb/engine.py).
"""

from __future__ import annotations

import ctypes
import functools
from ctypes import POINTER, c_char, c_char_p, c_int, c_int64, c_size_t, c_uint, c_void_p

from homekb.api import errors

# SWI-Prolog.h
_PL_STRING = 6
_CVT_ATOM, _CVT_STRING, _CVT_INTEGER, _CVT_FLOAT = 0x0001, 0x0002, 0x0008, 0x0020
_REP_UTF8 = 0x00100000
_PL_Q_NODEBUG, _PL_Q_CATCH_EXCEPTION = 0x04, 0x08
_TEXT_OUT = _CVT_ATOM | _CVT_STRING | _CVT_INTEGER | _CVT_FLOAT | _REP_UTF8


class _C:
    """The libswipl functions a door uses, with their exact signatures (pyswip's own
    wrappers of some take Python str, which they pass as Latin-1). Bound on a private
    handle, so that the signatures set here never change pyswip's."""

    def __init__(self) -> None:
        # Imported here, not at the top: importing pyswip starts Prolog in the importing
        # thread, and the engine's owner thread must be the one that starts it.
        from pyswip.core import _lib

        lib = ctypes.CDLL(_lib._name, mode=ctypes.RTLD_GLOBAL)

        def bind(name: str, argtypes: list, restype):
            fn = getattr(lib, name)
            fn.argtypes, fn.restype = argtypes, restype
            return fn

        self.open_frame = bind("PL_open_foreign_frame", [], c_size_t)
        self.discard_frame = bind("PL_discard_foreign_frame", [c_size_t], None)
        self.new_refs = bind("PL_new_term_refs", [c_int], c_size_t)
        self.put_chars = bind("PL_put_chars", [c_size_t, c_int, c_size_t, c_char_p], c_int)
        self.put_int64 = bind("PL_put_int64", [c_size_t, c_int64], c_int)
        self.get_nchars = bind("PL_get_nchars",
                               [c_size_t, POINTER(c_size_t), POINTER(POINTER(c_char)), c_uint], c_int)
        self.get_int64 = bind("PL_get_int64", [c_size_t, POINTER(c_int64)], c_int)
        self.predicate = bind("PL_predicate", [c_char_p, c_int, c_char_p], c_void_p)
        self.call_predicate = bind("PL_call_predicate", [c_void_p, c_int, c_void_p, c_size_t], c_int)
        self.exception = bind("PL_exception", [c_size_t], c_size_t)


@functools.cache
def _c() -> _C:
    return _C()


class PrologDoor:
    """``module:name/arity`` whose first arguments are given (bytes as a UTF-8 string, int
    as an integer) and whose remaining ones are read back after its first solution, as
    text (atoms, strings, floats) or int (integers)."""

    def __init__(self, module: str, name: str, arity: int) -> None:
        self._c = c = _c()
        self._pred = c.predicate(name.encode(), arity, module.encode())
        self._arity = arity
        self._name = f"{module}:{name}/{arity}"

    def __call__(self, *inputs: bytes | int) -> list[str | int] | None:
        """The outputs of the first solution, or None when the predicate fails."""
        if len(inputs) > self._arity:
            raise ValueError(f"{self._name} takes at most {self._arity} inputs")
        c = self._c
        frame = c.open_frame()
        try:
            base = c.new_refs(self._arity)
            for i, value in enumerate(inputs):
                if not self._put(base + i, value):
                    raise errors.EngineError(f"could not pass argument {i + 1} to {self._name}")
            if not c.call_predicate(None, _PL_Q_NODEBUG | _PL_Q_CATCH_EXCEPTION, self._pred, base):
                if c.exception(0):
                    raise errors.EngineError(f"{self._name} raised an exception")
                return None
            return [self._read(base + i) for i in range(len(inputs), self._arity)]
        finally:
            c.discard_frame(frame)

    def _put(self, ref: int, value: bytes | int) -> bool:
        if isinstance(value, int):
            return self._c.put_int64(ref, value)
        return self._c.put_chars(ref, _PL_STRING | _REP_UTF8, len(value), value)

    def _read(self, ref: int) -> str | int:
        c, number = self._c, c_int64()
        if c.get_int64(ref, ctypes.byref(number)):
            return number.value
        length, chars = c_size_t(), POINTER(c_char)()
        if not c.get_nchars(ref, ctypes.byref(length), ctypes.byref(chars), _TEXT_OUT):
            raise errors.EngineError(f"{self._name} gave an answer that is not text")
        return ctypes.string_at(chars, length.value).decode("utf-8")
