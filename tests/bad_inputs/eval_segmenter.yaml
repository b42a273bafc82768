name: x
segmenters: [oracle, magic]
