# Explanations of the validation rows (results/tables/validation.csv) that differ from the thesis
# by more than 5 %, keyed by the exact `case` text. The report prints the text as it is (escaped).
# A case without an entry gets `default`, which is marked TODO so it cannot pass unnoticed.
default: >-
  TODO (lead): not explained yet. Candidate causes, to be checked one by one: the unstated nominal
  load N0 (calibrated on one case only, so every other value is a prediction), the thesis's own
  three-pass iteration against our converged solution, the appendix program's departures from the
  printed equations (tyre-moment sign, front camber, rear D0 typo), and our reading of the tables.
cases: {}
