"""The parser's symbolic powers (issue 13, item 11) agree with Word arithmetic.

Powers of words longer than one letter are kept as ``conj core^n conj^-1`` until their
letters are needed; nested powers multiply exponents and ``w^n w^-m`` adds them. These
properties check the parsed value of random expression trees against the same expression
evaluated with :class:`fpgroups.Word` (free reduction at every step, an independent
implementation).
"""

from hypothesis import given, settings, strategies as st

from fpgroups import Presentation, Word

P = Presentation(["a", "b", "c"], [])
LETTERS = {"a": Word([1]), "A": Word([-1]), "b": Word([2]), "B": Word([-2]), "c": Word([3]),
           "C": Word([-3])}


def _trees():
    leaf = st.sampled_from(sorted(LETTERS)).map(lambda x: (x, LETTERS[x]))

    def extend(children):
        product = st.lists(children, min_size=1, max_size=4).map(
            lambda xs: (" ".join(t for t, _ in xs), Word.product(w for _, w in xs)))
        power = st.tuples(children, st.integers(-6, 6)).map(
            lambda p: (f"({p[0][0]})^{p[1]}", p[0][1] ** p[1]))
        inverse = children.map(lambda c: (f"({c[0]})^-1", c[1].inverse()))
        return st.one_of(product, power, inverse)
    return st.recursive(leaf, extend, max_leaves=12)


@settings(max_examples=300, deadline=None)
@given(_trees())
def test_parsed_value_is_the_word_arithmetic_value(tree):
    text, word = tree
    assert P.word(text) == word


@settings(max_examples=100, deadline=None)
@given(_trees(), st.integers(1, 5), st.integers(-5, 5), st.integers(-5, 5))
def test_powers_of_powers_and_their_products(tree, k, m, n):
    text, w = tree
    value = P.word(f"(({text})^{k})^{m} (({text})^{k})^{n}")
    assert value == (w ** k) ** m * (w ** k) ** n
    assert P.word(f"(({text})^{k})^{m} (({text})^{k})^{-m}") == Word()


def test_huge_nested_powers_cancel_without_being_built():
    # 2^22 copies each: built, these took seconds and hundreds of MB
    assert P.word("(" * 22 + "a b" + ")^2" * 22 + " (B A)^4194304") == Word()
    assert P.word("(" * 23 + "c (a B) C" + ")^2" * 22 + ")^0 c") == Word([3])
