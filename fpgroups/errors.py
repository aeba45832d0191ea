"""Exceptions raised by fpgroups.

Every error the library raises on bad input derives from :class:`FPGroupsError`, so
callers can catch one type; the subclasses say what went wrong and carry the
offending value (token, position, generator, relator index) as attributes.

Examples
--------
>>> import fpgroups as fg
>>> try:
...     fg.Presentation.parse("<a, b | a c>")
... except fg.UnknownGeneratorError as e:
...     print(e.name)
c
"""

from __future__ import annotations


__all__ = [
    "FPGroupsError",
    "ParseError",
    "UnknownGeneratorError",
    "InvalidWordError",
    "InvalidPresentationError",
    "VerificationError",
    "TietzeError",
    "InvalidArgumentError",
    "WordTooLongError",
    "NestingTooDeepError",
    "InvalidOrderingError",
    "InvalidRuleError",
    "UnknownGroupError",
    "InvalidPermutationActionError",
    "UnknownExampleError",
    "UnreadableInputError",
    "HomomorphismError",
    "SolverError",
    "NotProvenError",
    "BudgetExceededError",
    "EnumerationBudgetError",
    "MissingExtraError",
    "BatchError",
    "TaskTimeoutError",
    "WorkerDiedError",
    "UnreachableSchedulerError",
]


class FPGroupsError(Exception):
    """Root of every exception raised by fpgroups.

    Every subclass pickles with its message and attributes (process pools and Dask send
    exceptions back by pickle), whatever its constructor's signature: :meth:`__reduce__`
    rebuilds the instance from ``args`` and its ``__dict__`` without calling ``__init__``.
    """

    def __reduce__(self):
        return _rebuild_error, (type(self), self.args, dict(self.__dict__))


class InvalidWordError(FPGroupsError, ValueError):
    """A word was built from letters that are not nonzero integers in range."""

    def __init__(self, message: str, letter: object = None, index: int | None = None):
        super().__init__(message)
        self.letter = letter
        self.index = index


class ParseError(FPGroupsError, ValueError):
    """Text could not be parsed; names the position and the offending token.

    Attributes
    ----------
    text : str
        The whole input.
    position : int
        0-based offset of the offending token in ``text``.
    token : str
        The offending token ('' at end of input).
    """

    def __init__(self, reason: str, text: str = "", position: int = 0, token: str = ""):
        self.reason = reason
        self.text = text
        self.position = position
        self.token = token
        where = f"at position {position}"
        shown = repr(token) if token else "end of input"
        message = f"{reason} {where} (found {shown})"
        if text and len(text) <= 200:
            message += f"\n  {text}\n  {' ' * position}^"
        super().__init__(message)


class UnknownGeneratorError(ParseError):
    """A word names a generator that the presentation does not have."""

    def __init__(self, name: str, generators: tuple[str, ...] = (), text: str = "",
                 position: int = 0):
        self.name = name
        self.generators = tuple(generators)
        known = ", ".join(self.generators) if self.generators else "none"
        super().__init__(
            f"unknown generator {name!r} (generators: {known}; write products of "
            "multi-letter names with spaces or '*')",
            text, position, name)


class InvalidPresentationError(FPGroupsError, ValueError):
    """A presentation's generators or relators are inconsistent."""


class VerificationError(FPGroupsError):
    """A claimed isomorphism, homomorphism or certificate failed its check.

    Attributes
    ----------
    check : str
        Which check failed.
    """

    def __init__(self, message: str, check: str = ""):
        super().__init__(message)
        self.check = check


class WordTooLongError(ParseError, InvalidWordError):
    """A word would expand past the length limit (``max_word_length``, default 10^7).

    Raised before the word is built, so a short text such as ``a^100000000`` cannot ask
    for gigabytes; ``length`` is the length it would have had (after free reduction).
    """

    def __init__(self, reason: str, text: str = "", position: int = 0, token: str = "",
                 length: int = 0):
        super().__init__(reason, text, position, token)
        self.length = length


class NestingTooDeepError(ParseError):
    """Brackets are nested deeper than the parser reads (``MAX_NESTING`` levels)."""


class InvalidArgumentError(FPGroupsError, ValueError):
    """An argument has a type or value the function cannot use (the message names it)."""


class InvalidOrderingError(InvalidArgumentError):
    """A reduction ordering was asked for that is not a total order of the letters."""


class InvalidRuleError(InvalidArgumentError):
    """A hand-made rewriting rule is not a pair of words in the presentation's letters."""


class UnknownGroupError(InvalidArgumentError):
    """A finite group was named or given that the function does not know how to build."""


class InvalidPermutationActionError(InvalidArgumentError):
    """A coset table or permutation action is not a transitive action of the group.

    The message names the generator whose entry is not a permutation, or the relator and
    coset that fail, or the coset that cannot be reached.
    """


class UnknownExampleError(FPGroupsError, LookupError):
    """No catalogue entry (:mod:`fpgroups.examples`) has this name."""


class UnreadableInputError(InvalidArgumentError):
    """An input file cannot be read (missing, unreadable, or not text)."""


class TietzeError(FPGroupsError, ValueError):
    """A Tietze move was asked for that is not valid on this presentation."""


class HomomorphismError(FPGroupsError, ValueError):
    """Images given for a homomorphism do not fit its source or target."""


class SolverError(FPGroupsError):
    """A word-problem solver cannot be built or cannot answer."""


class NotProvenError(SolverError):
    """An answer was required to be proven, and the method could not prove it."""


class BudgetExceededError(SolverError):
    """A procedure ran out of its time, rule or length budget (``on_budget="raise"``).

    Attributes
    ----------
    partial : object
        What the procedure had when it stopped: the result ``on_budget="return"`` gives.
    budget : str
        Which bound ran out, e.g. ``'max_seconds=0.5'``.
    """

    def __init__(self, message: str, partial: object = None, budget: str = ""):
        super().__init__(message)
        self.partial = partial
        self.budget = budget


class EnumerationBudgetError(BudgetExceededError):
    """A coset enumeration stopped at a bound (``max_cosets``, ``max_seconds``) unfinished.

    A stopped enumeration never reports an index: the incomplete table bounds nothing.

    Attributes
    ----------
    partial : object
        The :class:`~fpgroups.cosets.CosetEnumeration` runner as it stopped (resumable).
    budget : str
        Which bound ran out, e.g. ``'max_cosets=1000'`` or ``'max_seconds=0.5'``.
    """


class MissingExtraError(FPGroupsError, ImportError):
    """An optional dependency is not installed; the message names the extra to install.

    Attributes
    ----------
    extra : str
        The extra of ``pyproject.toml`` that brings it (``pip install fpgroups[extra]``).
    package : str
        The missing package.
    """

    def __init__(self, feature: str, package: str, extra: str):
        super().__init__(f"{feature} needs {package}, which is not installed: "
                         f"pip install 'fpgroups[{extra}]' (or pip install {package})")
        self.extra = extra
        self.package = package


class BatchError(FPGroupsError):
    """A task of a batch run failed outside its function (:func:`fpgroups.batch.run_batch`).

    Attributes
    ----------
    index : int
        0-based position of the task's item in the input.
    item : str
        A short ``repr`` of the item.
    """

    def __init__(self, message: str, index: int = -1, item: str = ""):
        super().__init__(message)
        self.index = index
        self.item = item


class TaskTimeoutError(BatchError, TimeoutError):
    """A batch task ran longer than its per-task ``timeout``.

    Attributes
    ----------
    timeout : float
        The per-task limit in seconds.
    """

    def __init__(self, message: str, index: int = -1, item: str = "", timeout: float = 0.0):
        super().__init__(message, index, item)
        self.timeout = timeout


class WorkerDiedError(BatchError):
    """The worker process running a batch task died (killed, out of memory, crashed).

    Attributes
    ----------
    exitcode : int or None
        The worker's exit code (``-9``: killed by SIGKILL); None when not known.
    """

    def __init__(self, message: str, index: int = -1, item: str = "",
                 exitcode: int | None = None):
        super().__init__(message, index, item)
        self.exitcode = exitcode


class UnreachableSchedulerError(FPGroupsError, ConnectionError):
    """No Dask scheduler answers at the address given (:func:`fpgroups.batch.open_executor`).

    Attributes
    ----------
    address : str
        The scheduler address that was tried.
    """

    def __init__(self, message: str, address: str = ""):
        super().__init__(message)
        self.address = address


def _rebuild_error(cls: type, args: tuple, state: dict) -> BaseException:
    """Rebuild a pickled error: ``args`` as given, attributes from ``state``, no ``__init__``."""
    error = cls.__new__(cls, *args)
    error.args = args
    error.__dict__.update(state)
    return error
