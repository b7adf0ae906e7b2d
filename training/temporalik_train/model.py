"""The network: an LSTM stack and a dense output layer, with the data set's normalisation baked around it."""

import torch
from torch import nn


class Regressor(nn.Module):
    """LSTM layers and a linear read-out on normalised features; what training optimises (and DDP wraps)."""

    def __init__(self, input_size, output_size, layers, hidden, dropout):
        super().__init__()
        self.lstm = nn.LSTM(input_size, hidden, num_layers=layers, batch_first=True,
                            dropout=dropout if layers > 1 else 0.0)
        self.dense = nn.Linear(hidden, output_size)

    def forward(self, xn, h0=None, c0=None):
        state = None if h0 is None else (h0, c0)
        out, (hn, cn) = self.lstm(xn, state)
        return self.dense(out), hn, cn


class TemporalIKNet(nn.Module):
    """Raw features in, raw encoding out: x [batch, seq, F_in], h0/c0 [layers, batch, hidden] -> y, hn, cn.
    This is the graph that is exported; the runtime runs it with seq = 1 and carries hn/cn."""

    def __init__(self, input_size, output_size, layers, hidden, dropout=0.0, x_mean=None, x_std=None,
                 y_mean=None, y_std=None):
        super().__init__()
        self.input_size, self.output_size, self.layers, self.hidden = input_size, output_size, layers, hidden
        self.core = Regressor(input_size, output_size, layers, hidden, dropout)

        def buf(v, n, fill):
            return torch.full((n,), fill) if v is None else torch.as_tensor(v, dtype=torch.float32).reshape(n)

        self.register_buffer("x_mean", buf(x_mean, input_size, 0.0))
        self.register_buffer("x_inv_std", 1.0 / buf(x_std, input_size, 1.0))
        self.register_buffer("y_mean", buf(y_mean, output_size, 0.0))
        self.register_buffer("y_std", buf(y_std, output_size, 1.0))

    def normalise_x(self, x):
        return (x - self.x_mean) * self.x_inv_std

    def normalise_y(self, y):
        return (y - self.y_mean) / self.y_std

    def forward(self, x, h0, c0):
        yn, hn, cn = self.core(self.normalise_x(x), h0, c0)
        return yn * self.y_std + self.y_mean, hn, cn

    def zero_state(self, batch):
        z = torch.zeros(self.layers, batch, self.hidden)
        return z, z.clone()

    def parameter_count(self):
        return sum(p.numel() for p in self.parameters())

    def hyperparameters(self):
        return {"input_size": self.input_size, "output_size": self.output_size, "layers": self.layers,
                "hidden": self.hidden}
