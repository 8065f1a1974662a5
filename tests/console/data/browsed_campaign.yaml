# The campaign the browser watches (chromium_campaign_test.py): four runs of the characterisation
# sheet, clear air then the paper's smoke at 30 m, 15 m and 5 m visibility, each a few seconds on
# the wall clock, so that the page, updated 20 times a second, shows each run pending, running and
# done.
campaign: browsed
experiment: browsed_sheet.yaml
sweep:
  key: obscurant
  values:
    - {type: none}
    - {type: uniform, visibility_m: 30}
    - {type: uniform, visibility_m: 15}
    - {type: uniform, visibility_m: 5}
seeds: [1]
