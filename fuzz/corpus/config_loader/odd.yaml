a: &a [*a]
b: {c: [1, {d: "x"}], e: !!str 3}
