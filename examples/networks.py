"""Grasp networks written in PyTorch, the way a lab writes its own detector.

Both take a [N, C, S, S] float32 crop and return the field's four maps, each [N, 1, S, S]:
grasp quality, cos 2theta, sin 2theta and opening width (width x 150 = pixels).

- GGCNN: the GG-CNN of Morrison, Corke and Leitner (RSS 2018), rebuilt from the layer table in
  ../shared/models/ggcnn_cornell/README.md so that the authors' released state dict loads into it.
- GRConvNetStyle: a small network in the style of GR-ConvNet (Kumra et al. 2020): three strided
  convolutions, residual blocks, transposed convolutions back to the input size, four 1x1-ish heads.
  Depth + RGB in (4 channels: depth, r, g, b), as GR-ConvNet.

Needs only Debian's python3-torch.
"""
import torch
from torch import nn
import torch.nn.functional as F


class GGCNN(nn.Module):
    """Depth only, 1 x 1 x 300 x 300 in, four 300 x 300 maps out."""

    def __init__(self):
        super().__init__()
        self.conv1 = nn.Conv2d(1, 32, kernel_size=9, stride=3, padding=3)
        self.conv2 = nn.Conv2d(32, 16, kernel_size=5, stride=2, padding=2)
        self.conv3 = nn.Conv2d(16, 8, kernel_size=3, stride=2, padding=1)
        self.convt1 = nn.ConvTranspose2d(8, 8, kernel_size=3, stride=2, padding=1, output_padding=1)
        self.convt2 = nn.ConvTranspose2d(8, 16, kernel_size=5, stride=2, padding=2, output_padding=1)
        self.convt3 = nn.ConvTranspose2d(16, 32, kernel_size=9, stride=3, padding=3, output_padding=1)
        self.pos_output = nn.Conv2d(32, 1, kernel_size=2)
        self.cos_output = nn.Conv2d(32, 1, kernel_size=2)
        self.sin_output = nn.Conv2d(32, 1, kernel_size=2)
        self.width_output = nn.Conv2d(32, 1, kernel_size=2)

    def forward(self, x):
        x = F.relu(self.conv1(x))
        x = F.relu(self.conv2(x))
        x = F.relu(self.conv3(x))
        x = F.relu(self.convt1(x))
        x = F.relu(self.convt2(x))
        x = F.relu(self.convt3(x))
        return self.pos_output(x), self.cos_output(x), self.sin_output(x), self.width_output(x)


class ResidualBlock(nn.Module):
    def __init__(self, channels):
        super().__init__()
        self.conv1 = nn.Conv2d(channels, channels, 3, padding=1)
        self.bn1 = nn.BatchNorm2d(channels)
        self.conv2 = nn.Conv2d(channels, channels, 3, padding=1)
        self.bn2 = nn.BatchNorm2d(channels)

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)))
        return x + self.bn2(self.conv2(y))


class GRConvNetStyle(nn.Module):
    """4 x 224 x 224 in (depth, r, g, b), four 224 x 224 maps out, as one [N, 4, H, W] tensor."""

    def __init__(self, input_channels=4, channels=16, blocks=3):
        super().__init__()
        self.conv1 = nn.Conv2d(input_channels, channels, 9, stride=1, padding=4)
        self.bn1 = nn.BatchNorm2d(channels)
        self.conv2 = nn.Conv2d(channels, 2 * channels, 4, stride=2, padding=1)
        self.bn2 = nn.BatchNorm2d(2 * channels)
        self.conv3 = nn.Conv2d(2 * channels, 4 * channels, 4, stride=2, padding=1)
        self.bn3 = nn.BatchNorm2d(4 * channels)
        self.res = nn.Sequential(*[ResidualBlock(4 * channels) for _ in range(blocks)])
        self.up1 = nn.ConvTranspose2d(4 * channels, 2 * channels, 4, stride=2, padding=1)
        self.up2 = nn.ConvTranspose2d(2 * channels, channels, 4, stride=2, padding=1)
        self.heads = nn.Conv2d(channels, 4, 3, padding=1)  # quality, cos 2theta, sin 2theta, width

    def forward(self, x):
        x = F.relu(self.bn1(self.conv1(x)))
        x = F.relu(self.bn2(self.conv2(x)))
        x = F.relu(self.bn3(self.conv3(x)))
        x = self.res(x)
        x = F.relu(self.up1(x))
        x = F.relu(self.up2(x))
        maps = self.heads(x)
        # quality and width in [0, 1], the angle channels in [-1, 1]
        return torch.cat([torch.sigmoid(maps[:, 0:1]), torch.tanh(maps[:, 1:3]), torch.sigmoid(maps[:, 3:4])], 1)
