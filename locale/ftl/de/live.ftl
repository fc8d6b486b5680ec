# Handscope: live texts (de). docs/translating.md says how to edit this file.

