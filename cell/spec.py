"""The braille constraints a dot must meet: one place for them.

Paper section 2: dot height 0.4 to 0.9 mm (Library of Congress 2014) and a blocking force above
50 mN (Runyan and Blazie 2011, the World Blind Union's figure for a reading finger); section 3.2:
a critical field of at most 500 mT, the upper end of the h-MRE's linear B-H range.
"""
HEIGHT_RANGE_MM = (0.4, 0.9)
MIN_BLOCKING_FORCE_MN = 50.0
MAX_CRITICAL_FIELD_MT = 500.0
