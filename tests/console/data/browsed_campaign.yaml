# The campaign the browser watches (chromium_campaign_test.py): three runs of the characterisation
# sheet, clear air then the paper's smoke at 15 m and 5 m visibility, each a few seconds on the
# wall clock, so that a page polled 20 times a second sees every run pending, running and done.
campaign: browsed
experiment: browsed_sheet.yaml
sweep:
  key: obscurant
  values:
    - {type: none}
    - {type: uniform, visibility_m: 15}
    - {type: uniform, visibility_m: 5}
seeds: [1]
