"""Every picture wxavoid draws, in one style: maps of plans and runs (maps.py, runs.py), the
HTML map (html_map.py), charts (charts.py); basemap.py holds the offline coastlines."""
