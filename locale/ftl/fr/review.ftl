# Handscope: review texts (fr). docs/translating.md says how to edit this file.

