name: x
policies: [pilepick, greedy]
