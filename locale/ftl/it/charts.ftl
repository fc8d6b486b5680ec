# Handscope: charts texts (it). docs/translating.md says how to edit this file.

