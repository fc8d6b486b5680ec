# Handscope: app texts (en). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

# A field's hint: how a date is typed in this language.
date-pattern = YYYY-MM-DD
# A study's day number, when a session has no calendar date.
date-study-day = day { $day }
# The word typed before a study's day number ("day 3").
date-study-day-word = day

## The language switch

language-label = Language
