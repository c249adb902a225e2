#!/usr/bin/env bash
# Checks every relative Markdown link `](path)` and `](path#anchor)` in README.md and docs/*.md:
# the file must exist, and an anchor must be the GitHub slug of a heading in the target page
# (lower case, punctuation dropped, spaces as hyphens; the -1 suffix of a repeated heading is not
# modelled). Links to http(s) and mailto are skipped.
#   scripts/check_doc_links.sh        prints each broken link; exit 1 if there is any
set -euo pipefail
cd "$(dirname "$0")/.."

slugs() {  # slugs FILE: the anchors of FILE's headings, one a line (headings in code blocks skipped)
  awk '/^```/ { code = !code; next } !code && /^#+ / { sub(/^#+ /, ""); print }' "$1" |
    tr 'A-Z' 'a-z' | sed -E 's/[^a-z0-9 _-]//g; s/ /-/g'
}

broken=0 links=0
for page in README.md docs/*.md; do
  dir=$(dirname "$page")
  while IFS= read -r link; do
    target=${link%%#*}
    anchor=""
    [[ $link == *"#"* ]] && anchor=${link#*#}
    case $target in http://* | https://* | mailto:*) continue ;; esac
    links=$((links + 1))
    file=$page
    [ -n "$target" ] && file="$dir/$target"
    if [ ! -e "$file" ]; then
      echo "$page: ($link): no file $file"
      broken=$((broken + 1))
    elif [ -n "$anchor" ] && ! slugs "$file" | grep -qxF -- "$anchor"; then
      echo "$page: ($link): no heading with anchor #$anchor in $file"
      broken=$((broken + 1))
    fi
  done < <(grep -oE '\]\([^)[:space:]]+\)' "$page" | sed -E 's/^\]\((.*)\)$/\1/')
done
echo "$links relative links checked, $broken broken"
[ "$broken" -eq 0 ]
