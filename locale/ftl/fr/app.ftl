# Handscope: app texts (fr). docs/translating.md says how to edit this file.

## Dates, as the locale writes them

date-pattern = JJ/MM/AAAA
date-study-day = jour { $day }
date-study-day-word = jour

## The language switch

language-label = Langue
