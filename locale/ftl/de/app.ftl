# Handscope: app texts (de). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = TT.MM.JJJJ
date-study-day = Tag { $day }
date-study-day-word = Tag

## The language switch

language-label = Sprache
