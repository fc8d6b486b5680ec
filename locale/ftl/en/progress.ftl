# Handscope: progress texts (en). docs/translating.md says how to edit this file.

