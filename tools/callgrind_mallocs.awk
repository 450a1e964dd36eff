# The number of calls to malloc that a callgrind output file records:
#   awk -f tools/callgrind_mallocs.awk FILE
# (callgrind names a function once as "fn=(id) name", then by "(id)" alone;
# each "calls=COUNT ..." line after a "cfn=" of malloc counts COUNT calls.)
match($0, /^c?fn=\([0-9]+\)/) {
    id = substr($0, RSTART, RLENGTH); sub(/^c?fn=/, "", id)
    if (substr($0, RLENGTH + 1) == " malloc") is_malloc[id] = 1
    pending = ($0 ~ /^cfn=/) && (id in is_malloc)
    next
}
pending && /^calls=/ { split($0, c, /[= ]/); total += c[2] }
{ pending = 0 }
END { print total + 0 }
