# Handscope: app texts (it). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = GG/MM/AAAA
date-study-day = giorno { $day }
date-study-day-word = giorno

## The language switch

language-label = Lingua
