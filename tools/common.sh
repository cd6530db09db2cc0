# What the table scripts share (sourced, not run): a scratch folder removed on exit, and the landmark count
# of a project file.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
landmarks() { python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["landmarks"]))' "$1"; }
