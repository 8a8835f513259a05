"""Unified English Braille general and technical symbols as data, one table a concept.

Sources, cited per table: "UEB §n" is The Rules of Unified English Braille, 2nd ed., ICEB 2013
(Section 3, General Symbols and Indicators, and Section 4, Letters and Their Modifiers); "Tech
§n" is Unified English Braille Guidelines for Technical Material, ICEB 2008, updated 2014 (§3
signs of operation, comparison and omission; §4 spatial layout, tally marks and diagrams; §5
grouping devices; §6 fractions) with the symbols list that accompanies it; a table whose
symbols the Guidelines treat by topic (sets, logic, geometry, calculus) names the topic. Each
value is also the one liblouis's en-ueb-symbols_harness.yaml (which quotes the ICEB symbols
list) expects; tests/test_ueb_harness.py runs that file. Symbols are written as Unicode
braille (⠠ is dot 6). Negated forms (≠, ∉, ⊄...) are not listed: Unicode decomposes them into
the symbol and a combining long solidus, which becomes the negation sign NEGATION after it.
"""

# Tech §3 (and UEB §3.17, whose +, =, ×, ÷, −, <, > are in ueb_tables.SYMBOLS): signs of
# operation and comparison beyond the basic ones.
OPERATION_AND_COMPARISON = {
    "\u00b1": "⠸⠖",     # ± plus or minus
    "\u2213": "⠸⠤",     # ∓ minus or plus
    "\u22c5": "⠐⠲",     # ⋅ multiplication dot
    "\u2217": "⠐⠔",     # ∗ asterisk operator
    "\u2218": "⠐⠴",     # ∘ ring operator (hollow dot)
    "\u221a": "⠐⠩",     # √ radical (without vinculum)
    "\u221d": "⠸⠐⠶",    # ∝ proportional to
    "\u2236": "⠒",      # ∶ ratio (UEB §3.17)
    "\u2237": "⠒⠒",     # ∷ proportion (UEB §3.17)
    "\u223c": "⠈⠔",     # ∼ tilde operator (UEB §3.25)
    "\u2243": "⠸⠔",     # ≃ asymptotically equal to
    "\u2245": "⠐⠸⠔",    # ≅ approximately equal to (tilde over equals)
    "\u2248": "⠘⠔",     # ≈ almost equal to (tilde over tilde)
    "\u224f": "⠘⠐⠶",    # ≏ difference between
    "\u2251": "⠨⠐⠶",    # ≑ geometrically equal to
    "\u2261": "⠸⠿",     # ≡ identical to
    "\u2264": "⠸⠈⠣",    # ≤ less than or equal to
    "\u2265": "⠸⠈⠜",    # ≥ greater than or equal to
    "\u226a": "⠨⠈⠣",    # ≪ much less than
    "\u226b": "⠨⠈⠜",    # ≫ much greater than
}

# Tech (set theory and logic).
SETS_AND_LOGIC = {
    "\u2200": "⠘⠁",     # ∀ for all
    "\u2203": "⠘⠢",     # ∃ there exists
    "\u2205": "⠈⠚",     # ∅ empty set
    "\u2208": "⠘⠑",     # ∈ element of
    "\u220b": "⠈⠘⠑",    # ∋ contains as member
    "\u2282": "⠘⠣",     # ⊂ subset of
    "\u2283": "⠘⠜",     # ⊃ superset of
    "\u2286": "⠸⠘⠣",    # ⊆ subset of or equal to
    "\u2287": "⠸⠘⠜",    # ⊇ superset of or equal to
    "\u228a": "⠨⠘⠣",    # ⊊ proper subset
    "\u228b": "⠨⠘⠜",    # ⊋ proper superset
    "\u2229": "⠨⠦",     # ∩ intersection
    "\u222a": "⠨⠖",     # ∪ union
    "\u2216": "⠸⠡",     # ∖ set minus
    "\u2227": "⠈⠦",     # ∧ logical and
    "\u2228": "⠈⠖",     # ∨ logical or
    "\u00ac": "⠈⠹",     # ¬ not sign
    "\u2234": "⠠⠡",     # ∴ therefore
    "\u2235": "⠈⠌",     # ∵ because (since)
    "\u22a2": "⠸⠒",     # ⊢ right tack (proves)
    "\u22a6": "⠸⠒",     # ⊦ assertion
    "\u22a3": "⠈⠸⠒",    # ⊣ left tack (reverse assertion)
    "\u22a8": "⠘⠸⠒",    # ⊨ true (is valid)
    "\u2ae4": "⠨⠸⠒",    # ⫤ reverse "is valid"
    "\u22b2": "⠈⠸⠣",    # ⊲ normal subgroup of
    "\u22b3": "⠈⠸⠜",    # ⊳ contains as normal subgroup
    "\u22b4": "⠸⠸⠣",    # ⊴ normal subgroup of or equal to
    "\u22b5": "⠸⠸⠜",    # ⊵ contains as normal subgroup or equal to
    "|": "⠸⠳",          # vertical line (bar)
    "\u2223": "⠸⠳",     # ∣ divides
    "\u00a6": "⠨⠳",     # ¦ broken bar
    "\u2980": "⠼⠸⠇",    # ⦀ triple vertical bar delimiter
    "\u2af4": "⠼⠸⠇",    # ⫴ triple vertical bar binary relation
    "\u2afc": "⠼⠸⠇",    # ⫼ large triple vertical bar operator
}

# Tech (calculus and the large operators; Greek-letter forms follow UEB §4.5).
CALCULUS = {
    "\u2202": "⠈⠙",     # ∂ partial derivative (curly d)
    "\u2207": "⠘⠙",     # ∇ del, nabla
    "\u222b": "⠮",      # ∫ integral
    "\u222e": "⠈⠮",     # ∮ closed line integral
    "\u221e": "⠼⠿",     # ∞ infinity
    "\u2206": "⠠⠨⠙",    # ∆ increment (capital delta)
    "\u220f": "⠠⠨⠏",    # ∏ n-ary product (capital pi)
    "\u2211": "⠠⠨⠎",    # ∑ n-ary summation (capital sigma)
}

# Tech (geometry).
GEOMETRY = {
    "\u2220": "⠸⠪",     # ∠ angle
    "\u2221": "⠨⠸⠪",    # ∡ measured angle
    "\u22be": "⠼⠸⠪",    # ⊾ measured right angle
    "\u22a5": "⠼⠤",     # ⊥ perpendicular (up tack)
    "\u27c2": "⠼⠤",     # ⟂ perpendicular
    "\u2225": "⠼⠇",     # ∥ parallel to
    "\u29b5": "⠨⠚",     # ⦵ "normal" (circle crossed by a horizontal line)
}

# Tech §5 (grouping devices): angle brackets. U+2329/U+232A decompose to these.
ANGLE_BRACKETS = {
    "\u3008": "⠈⠣",     # 〈 opening angle bracket
    "\u3009": "⠈⠜",     # 〉 closing angle bracket
}

# UEB §3.22 (shapes): the shape indicator ⠫ with the shape; ⠸ filled, ⠨ shaded.
SHAPES = {
    "\u25a1": "⠫⠼⠙",    # □ square
    "\u25a0": "⠸⠫⠼⠙",   # ■ filled square
    "\u25a7": "⠨⠫⠼⠙",   # ▧ shaded square
    "\u25b3": "⠫⠼⠉",    # △ (equilateral) triangle
    "\u25b2": "⠸⠫⠼⠉",   # ▲ filled triangle
    "\u25cb": "⠫⠿",     # ○ circle
    "\u25cd": "⠨⠫⠿",    # ◍ shaded circle
    "\u25cf": "⠐⠔",     # ● black circle
}

# Tech §4 (tally marks and line segments of diagrams).
LINE_SEGMENTS = {
    "\u2502": "⠸",      # │ tally mark
    "\u250a": "⠘",      # ┊ variant vertical line segment
    "\u2551": "⠠⠸",     # ║ second variant vertical line segment
    "\u2571": "⠜",      # ╱ right-leaning diagonal line segment
    "\u2572": "⠣",      # ╲ left-leaning diagonal line segment
}

# UEB §3.2 (arrows): the arrow indicator ⠳ and the direction. liblouis's en-ueb-g1 puts the
# grade 1 symbol indicator before them, which only guards against a contracted reading (§5.7).
ARROWS = {
    "\u2192": "⠳⠕",     # → right arrow
    "\u2190": "⠳⠪",     # ← left arrow
    "\u2191": "⠳⠬",     # ↑ up arrow
    "\u2193": "⠳⠩",     # ↓ down arrow
    "\u21cc": "⠘⠸⠶",    # ⇌ equilibrium arrow (harpoons), Tech (chemistry)
}

# UEB §3.12 ditto, §3.16 female and male, §3.18 music accidentals, §3.28 (2019 update) check
# mark, §3.10 currency signs beyond those in ueb_tables.SYMBOLS.
OTHER_GENERAL_SYMBOLS = {
    "\u3003": "⠐⠂",     # 〃 ditto mark, UEB §3.12
    "\u2640": "⠘⠭",     # ♀ female (Venus), UEB §3.16
    "\u2642": "⠘⠽",     # ♂ male (Mars), UEB §3.16
    "\u266d": "⠼⠣",     # ♭ flat, UEB §3.18
    "\u266e": "⠼⠡",     # ♮ natural, UEB §3.18
    "\u266f": "⠼⠩",     # ♯ sharp, UEB §3.18
    "\u2713": "⠈⠩",     # ✓ check mark, UEB §3.28
    "\u2714": "⠈⠩",     # ✔ heavy check mark, UEB §3.28
    "\u20a3": "⠈⠋",     # ₣ French franc, UEB §3.10
    "\u20a6": "⠈⠝",     # ₦ naira, UEB §3.10
}

# UEB §4.2: a modifier written alone, without a letter, and tone letters (ICEB symbols list).
STANDALONE_MARKS = {
    "\u00b4": "⠘⠌",     # ´ acute accent
    "\u00a8": "⠘⠒",     # ¨ diaeresis
    "\u00af": "⠈⠤",     # ¯ macron
    "`": "⠨⠡",          # grave accent alone (backquote), ICEB symbols list
    "\u02e6": "⠘⠨⠉",    # ˦ high tone
    "\u02e7": "⠘⠨⠒",    # ˧ mid tone
    "\u02e8": "⠘⠨⠤",    # ˨ low tone
}

TABLES = (OPERATION_AND_COMPARISON, SETS_AND_LOGIC, CALCULUS, GEOMETRY, ANGLE_BRACKETS,
          SHAPES, LINE_SEGMENTS, ARROWS, OTHER_GENERAL_SYMBOLS, STANDALONE_MARKS)

# Tech §3: a line through a symbol (not equal, not an element of...) is ⠈⠱ after the symbol.
NEGATION = "⠈⠱"
NEGATING_MARKS = {"\u0338"}          # combining long solidus overlay (≠ is = U+0338)
