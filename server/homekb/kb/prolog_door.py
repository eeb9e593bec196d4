"""Calling a Prolog predicate with text and integers in and out, through SWI-Prolog's C interface.

Every API call crosses into Prolog as JSON text and comes back as JSON text, so the
crossing needs nothing of pyswip's term objects: building a ``Query`` of ``Functor``s and
reading ``Variable`` values back cost about 0.3 ms a call, several times what the
reasoner spends on a simple question (bench/bench_door.py measures both). Here a call is
one foreign frame, its argument term references filled with UTF-8 strings or integers,
``PL_call_predicate``, and the outputs read back as UTF-8 text.

A read's arguments may also go in as the term Prolog's JSON reader would have made of
them (``Args``: dicts, lists, strings, numbers, true / false / null), built here with a
few C calls: reading a request's JSON costs Prolog more than the simplest question does.

Only the thread that owns the Prolog engine may use a door (kb/engine.py).
"""

from __future__ import annotations

import ctypes
import functools
import math
from ctypes import POINTER, c_char, c_char_p, c_double, c_int, c_int64, c_size_t, c_uint, c_void_p
from dataclasses import dataclass
from typing import Any

from homekb.api import errors

# SWI-Prolog.h
_PL_ATOM, _PL_STRING = 2, 6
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

        # Short calls keep the GIL (PyDLL): each release would let the engine's callers
        # take the GIL back and keep it up to a switch interval, once per term built.
        # Only the call into Prolog itself lets the GIL go (CDLL).
        quick = ctypes.PyDLL(_lib._name, mode=ctypes.RTLD_GLOBAL)
        lib = ctypes.CDLL(_lib._name, mode=ctypes.RTLD_GLOBAL)

        def bind(name: str, argtypes: list, restype, on=quick):
            fn = getattr(on, name)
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
        self.call_predicate = bind("PL_call_predicate", [c_void_p, c_int, c_void_p, c_size_t], c_int, on=lib)
        self.exception = bind("PL_exception", [c_size_t], c_size_t)
        self.put_float = bind("PL_put_float", [c_size_t, c_double], c_int)
        self.put_nil = bind("PL_put_nil", [c_size_t], c_int)
        self.cons_list = bind("PL_cons_list", [c_size_t, c_size_t, c_size_t], c_int)
        self.put_dict = bind("PL_put_dict", [c_size_t, c_size_t, c_size_t, POINTER(c_size_t), c_size_t], c_int)
        self.new_atom = bind("PL_new_atom_mbchars", [c_int, c_size_t, c_char_p], c_size_t)
        self.unregister_atom = bind("PL_unregister_atom", [c_size_t], None)


@functools.cache
def _c() -> _C:
    return _C()


#: the most distinct dict keys kept as Prolog atoms (keys come from the API's code, not
#: from users; past this, a key's atom is made for the call and let go after it)
_MAX_KEYS = 4096


@dataclass(frozen=True)
class Args:
    """A request's arguments ready to become a Prolog term on the engine thread: strings
    already UTF-8 (a lone surrogate was refused on the caller's thread), keys too."""

    value: Any

    @classmethod
    def of(cls, value: Any, method: str) -> Args | None:
        """``value`` (the arguments of ``method``) prepared, or None where it holds what
        only the JSON door carries as the JSON reader would (a float that is not finite,
        an integer past 64 bits, a key that is not a string, a type JSON has not)."""
        try:
            return cls(_prepared(value))
        except _NotPlain:
            return None
        except UnicodeEncodeError as exc:
            raise not_unicode(exc, method) from None


def not_unicode(exc: UnicodeEncodeError, method: str) -> errors.InvalidArgument:
    """The error for text that cannot be UTF-8: a lone surrogate, from "\\uD800" in some input."""
    return errors.InvalidArgument(
        f"text that is not valid Unicode (U+{ord(exc.object[exc.start]):04X}, a lone surrogate) "
        f"in the arguments of {method}")


class _NotPlain(Exception):
    pass


def _prepared(v: Any) -> Any:
    # by exact type, most frequent first: a request has many strings and dicts
    t = type(v)
    if t is str:
        return v.encode("utf-8")
    if t is dict:
        out = {}
        for k, x in v.items():
            if type(k) is not str:
                raise _NotPlain
            out[k.encode("utf-8")] = _prepared(x)
        return out
    if t is list or t is tuple:
        return [_prepared(x) for x in v]
    if t is bool or v is None:
        return v
    if t is int and -(1 << 63) <= v < (1 << 63):
        return v
    if t is float and math.isfinite(v):
        return v
    raise _NotPlain


def _keys_array(n: int) -> Any:
    """A C array of n atoms (its type made once per size)."""
    return _KEY_ARRAYS[n]() if n < len(_KEY_ARRAYS) else (c_size_t * n)()


_KEY_ARRAYS = [c_size_t * max(n, 1) for n in range(33)]


class PrologDoor:
    """``module:name/arity`` whose first arguments are given (bytes as a UTF-8 string, int
    as an integer) and whose remaining ones are read back after its first solution, as
    text (atoms, strings, floats) or int (integers)."""

    def __init__(self, module: str, name: str, arity: int) -> None:
        self._c = c = _c()
        self._pred = c.predicate(name.encode(), arity, module.encode())
        self._arity = arity
        self._name = f"{module}:{name}/{arity}"
        self._atoms: dict[bytes, int] = {}

    def __call__(self, *inputs: bytes | int | Args) -> list[str | int] | None:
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

    def _put(self, ref: int, value: bytes | int | Args) -> bool:
        if isinstance(value, Args):
            return self._put_term(ref, value.value)
        if isinstance(value, int):
            return self._c.put_int64(ref, value)
        return self._c.put_chars(ref, _PL_STRING | _REP_UTF8, len(value), value)

    def _put_term(self, ref: int, v: Any) -> bool:
        """``v`` (prepared by Args.of) into ``ref``: as atom_json_dict/3 with strings as
        strings reads the same JSON."""
        c = self._c
        t = type(v)
        if t is bytes:
            return c.put_chars(ref, _PL_STRING | _REP_UTF8, len(v), v)
        if t is dict:
            return self._put_dict(ref, v)
        if t is list:
            if not c.put_nil(ref):
                return False
            head = c.new_refs(1)
            for x in reversed(v):
                if not (self._put_term(head, x) and c.cons_list(ref, head, ref)):
                    return False
            return True
        if v is None or t is bool:
            word = b"null" if v is None else b"true" if v else b"false"
            return c.put_chars(ref, _PL_ATOM | _REP_UTF8, len(word), word)
        if t is int:
            return c.put_int64(ref, v)
        return c.put_float(ref, v)

    def _put_dict(self, ref: int, v: dict[bytes, Any]) -> bool:
        c, n = self._c, len(v)
        keys = _keys_array(n)
        values = c.new_refs(n) if n else 0
        passing = []
        try:
            for i, (name, x) in enumerate(v.items()):
                atom = self._atoms.get(name)
                if atom is None:
                    atom = c.new_atom(_REP_UTF8, len(name), name)
                    if len(self._atoms) < _MAX_KEYS:
                        self._atoms[name] = atom
                    else:
                        passing.append(atom)
                if not self._put_term(values + i, x):
                    return False
                keys[i] = atom
            return c.put_dict(ref, 0, n, keys, values)
        finally:
            for atom in passing:  # the dict holds its own reference
                c.unregister_atom(atom)

    def _read(self, ref: int) -> str | int:
        c, number = self._c, c_int64()
        if c.get_int64(ref, ctypes.byref(number)):
            return number.value
        length, chars = c_size_t(), POINTER(c_char)()
        if not c.get_nchars(ref, ctypes.byref(length), ctypes.byref(chars), _TEXT_OUT):
            raise errors.EngineError(f"{self._name} gave an answer that is not text")
        return ctypes.string_at(chars, length.value).decode("utf-8")
