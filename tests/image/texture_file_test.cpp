// TextureFile on images that are not RGB, written through OpenImageIO as another program would:
// a one-channel and a grey-and-alpha 8-bit PNG read as grey in RGB lookups (pbrt-v4 reads their
// Y channel), and an RGBA image leaves its alpha out.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <vector>

#include "lumis/image/texture_file.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

class TextureFileChannels : public testing_support::TempDirTest {
  protected:
    // A 2 × 1 8-bit PNG of `channels` channels; texel x has value (x + 1) · 0.25 in channel 0 and
    // 0.9 in the others.
    std::string png(int channels) {
        const std::string path = file("c" + std::to_string(channels) + ".png");
        std::vector<float> px;
        for (int x = 0; x < 2; ++x)
            for (int c = 0; c < channels; ++c) px.push_back(c == 0 ? (x + 1) * 0.25f : 0.9f);
        auto out = OIIO::ImageOutput::create(path);
        EXPECT_TRUE(out);
        OIIO::ImageSpec spec(2, 1, channels, OIIO::TypeDesc::UINT8);
        if (channels == 2) spec.alpha_channel = 1;
        // The values are as the file stores them (PNG's alpha is unassociated): not divided by
        // alpha on the way out.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        EXPECT_TRUE(out->open(path, spec)) << out->geterror();
        EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data())) << out->geterror();
        out->close();
        return path;
    }
};

TEST_F(TextureFileChannels, GreyImagesAreGreyAndAlphaIsLeftOut) {
    TextureFileOptions o;
    o.filter = TextureFilter::point;
    o.encoding = color_encoding_from_name("linear");
    const TextureLookup second{0.75f, 0.5f};
    for (int channels : {1, 2}) {
        const TextureFile t(png(channels), o);
        EXPECT_EQ(t.channels(), channels);
        const Rgb v = t.rgb(second);
        EXPECT_NEAR(v.r, 0.5f, 1.0f / 255) << channels;
        EXPECT_NEAR(v.g, 0.5f, 1.0f / 255) << channels;
        EXPECT_NEAR(v.b, 0.5f, 1.0f / 255) << channels;
        EXPECT_NEAR(t.first_channel(second), 0.5f, 1.0f / 255) << channels;
    }
    const TextureFile rgba(png(4), o);
    const Rgb v = rgba.rgb(second);
    EXPECT_NEAR(v.r, 0.5f, 1.0f / 255);
    EXPECT_NEAR(v.g, 0.9f, 1.0f / 255); // as stored: not divided or multiplied by alpha
}

} // namespace
} // namespace lumis
